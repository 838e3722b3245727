import './style.css';
import { createApp } from 'vue';
import App from './Bare.vue';

createApp(App).mount('#app');
