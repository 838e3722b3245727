<!-- docs/frameworks.md, Vue: compilerOptions.isCustomElement (vite.config.js), so Vue leaves
     <poisson-tree> to the browser; props as attributes, the event as @saturated. -->
<script setup>
import 'poisson-tree/element';
import { ref } from 'vue';
const full = ref(0);
</script>

<template>
  <poisson-tree radius="20" speed="100000" seed="3" @saturated="full++"></poisson-tree>
  <output id="full">{{ full }}</output>
</template>
