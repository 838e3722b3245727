<!-- An SFC template under vue-tsc with strictTemplates: each @vue-expect-error line must be an
     error (else TS2578 fails the run). Without frameworks.d.ts's GlobalComponents, every tag
     here was "Property 'poisson-tree' does not exist on type '{}'". -->
<script setup lang="ts">
import 'poisson-tree/element';
import 'poisson-tree/explain';
import 'poisson-tree/stipple';
import { ref } from 'vue';
import type { PoissonTreeElement } from 'poisson-tree/element';
const heard = ref(0);
const el = ref<PoissonTreeElement | null>(null);
</script>

<template>
  <poisson-tree ref="el" class="hero" style="height: 200px" aria-label="trees" data-kind="hero" radius="8" loop seed="3" @saturated="heard++" />
  <poisson-tree :radius="8" scheme="dense" @saturated="(e: Event) => heard++" />
  <!-- @vue-expect-error radus is no attribute of it -->
  <poisson-tree radus="8" />
  <!-- @vue-expect-error scheme is classic or dense -->
  <poisson-tree scheme="fancy" />
  <!-- @vue-expect-error its event is saturated -->
  <poisson-tree @saturatd="heard++" />
  <pt-voronoi class="figure" />
  <pt-stipple src="portrait.jpg" />
  <!-- @vue-expect-error only pt-stipple has src -->
  <pt-voronoi src="portrait.jpg" />
</template>
