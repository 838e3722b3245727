<!-- The same without isCustomElement: what issue 33 saw ("Failed to resolve component: poisson-tree"). -->
<script setup>
import 'poisson-tree/element';
</script>

<template>
  <poisson-tree radius="20"></poisson-tree>
  <output id="full">0</output>
</template>
