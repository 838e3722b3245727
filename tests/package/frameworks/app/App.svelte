<!-- docs/frameworks.md, Svelte 5: props as attributes, the event as onsaturated. -->
<script>
  import 'poisson-tree/element';
  let full = $state(0);
  let radius = $state(20);
</script>

<poisson-tree {radius} speed="100000" seed="3" onsaturated={() => full++}></poisson-tree>
<output id="full">{full}</output>
