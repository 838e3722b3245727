// <poisson-tree> in the frameworks' templates, typed: React 19 (`React.JSX`, which @types/react 19
// reads instead of the global JSX), Preact, Vue 3 (SFC templates under vue-tsc, and Vue's JSX),
// Svelte 5 (`svelte/elements`) and the global JSX namespace (older React, others that read it).
// Each augments its framework's own table of elements, so there a misspelt attribute (`radus`)
// is a type error, and the events are typed the way each framework spells them. The explainer's
// figures (`pt-*`, attributes of their own: `<pt-stipple src>` only) are in each table too, but
// the global JSX, where explain.d.ts has them.
//
// No framework's types are imported: a project without React (or Vue, Svelte, Preact) loads this
// file with no error, skipLibCheck off included. Each augmentation takes its framework's host
// props by looking up that framework's own `div` in the table it augments (an interface may
// name itself), then puts ours in place of any of the same name.
import type { PoissonTreeAttributes, PoissonTreeElement } from './element.js';
import type { BridsonSteps, DartThrowing, FiveSeeds, GridCell, RandomVsPoisson, Spectrum, Tiling, Voronoi } from './explain.js';
import type { Stipple } from './stipple.js';

/** `Div`'s props (a framework's `div`) with `Ours` in place of any of the same name. */
type Host<Div, Ours> = Omit<Div, keyof Ours> & Ours;
/** What a framework's table holds under `div`, or nothing (the framework is not installed). */
type DivOf<Table> = Table extends { div: infer D } ? D : {};

/**
 * `<poisson-tree>` in React 19 and Preact: its attributes (set as properties), a ref to the
 * element, and `onsaturated`, in lower case: both add a listener for the event of that name
 * (`onSaturated` would listen for "Saturated", which never comes, so it is a type error here).
 * In Next.js, `onsaturated` misses the events after hydration (react#35446): use a ref and
 * `addEventListener` there (docs/frameworks.md).
 */
export interface PoissonTreeJSXProps extends PoissonTreeAttributes {
  ref?: Ref<PoissonTreeElement>;
  onsaturated?: (event: Event) => void;
}
/** `<poisson-tree>` in Vue: its attributes, and `@saturated` (`onSaturated` in Vue's JSX). */
export interface PoissonTreeVueProps extends PoissonTreeAttributes {
  onSaturated?: (event: Event) => void;
}
/** `<poisson-tree>` in Svelte 5: its attributes, and `onsaturated` (an event attribute). */
export interface PoissonTreeSvelteProps extends PoissonTreeAttributes {
  onsaturated?: (event: Event & { currentTarget: EventTarget & PoissonTreeElement }) => void;
}

/**
 * What a Vue template may write on any element: Vue's own (`PublicProps`, written out: this file
 * imports no framework) and the global attributes (vue-tsc passes `data-*` and `aria-*` on as
 * `dataX`, `ariaLabel`).
 */
interface VueHost {
  key?: PropertyKey;
  ref?: unknown;
  ref_for?: boolean;
  ref_key?: string;
  class?: unknown;
  style?: unknown;
  id?: string;
  title?: string;
  role?: string;
  tabindex?: number | string;
  hidden?: boolean | string;
  lang?: string;
  dir?: string;
  [aria: `aria${string}`]: unknown;
  [data: `data${string}`]: unknown;
}
/**
 * A custom element as vue-tsc checks one in an SFC template: a component whose `$props` and
 * `$emit` say what the template may write (vuejs.org, Vue and Web Components: Non-Vue Web
 * Components and TypeScript). They exist for the types only, not on the element.
 */
type VueElement<E, Props, Emit = (event: never) => void> = new () => E & {
  /** @deprecated For template type checking only: not on the element. */
  $props: Props & VueHost;
  /** @deprecated For template type checking only: not on the element. */
  $emit: Emit;
};

/** A ref to `E`, as React 19 and Preact take it. */
type Ref<E> = { current: E | null } | ((el: E | null) => void | (() => void)) | null;
/** The explainer's figures in React 19 and Preact: no attributes of their own but `<pt-stipple src>`; a ref. */
type Figure<Div, E> = Host<Div, { ref?: Ref<E> }>;

declare module 'react' {
  namespace JSX {
    interface IntrinsicElements {
      'poisson-tree': Host<DivOf<IntrinsicElements>, PoissonTreeJSXProps>;
      'pt-random-vs-poisson': Figure<DivOf<IntrinsicElements>, RandomVsPoisson>;
      'pt-dart-throwing': Figure<DivOf<IntrinsicElements>, DartThrowing>;
      'pt-grid-cell': Figure<DivOf<IntrinsicElements>, GridCell>;
      'pt-bridson-steps': Figure<DivOf<IntrinsicElements>, BridsonSteps>;
      'pt-five-seeds': Figure<DivOf<IntrinsicElements>, FiveSeeds>;
      'pt-voronoi': Figure<DivOf<IntrinsicElements>, Voronoi>;
      'pt-spectrum': Figure<DivOf<IntrinsicElements>, Spectrum>;
      'pt-tiling': Figure<DivOf<IntrinsicElements>, Tiling>;
      'pt-stipple': Figure<DivOf<IntrinsicElements>, Stipple> & { src?: string };
    }
  }
}
declare module 'preact' {
  namespace JSX {
    interface IntrinsicElements {
      'poisson-tree': Host<DivOf<IntrinsicElements>, PoissonTreeJSXProps>;
      'pt-random-vs-poisson': Figure<DivOf<IntrinsicElements>, RandomVsPoisson>;
      'pt-dart-throwing': Figure<DivOf<IntrinsicElements>, DartThrowing>;
      'pt-grid-cell': Figure<DivOf<IntrinsicElements>, GridCell>;
      'pt-bridson-steps': Figure<DivOf<IntrinsicElements>, BridsonSteps>;
      'pt-five-seeds': Figure<DivOf<IntrinsicElements>, FiveSeeds>;
      'pt-voronoi': Figure<DivOf<IntrinsicElements>, Voronoi>;
      'pt-spectrum': Figure<DivOf<IntrinsicElements>, Spectrum>;
      'pt-tiling': Figure<DivOf<IntrinsicElements>, Tiling>;
      'pt-stipple': Figure<DivOf<IntrinsicElements>, Stipple> & { src?: string };
    }
  }
}
// Vue's JSX reads the native elements from @vue/runtime-dom ('vue' re-exports it; an
// augmentation of 'vue' itself would not reach them).
declare module '@vue/runtime-dom' {
  interface IntrinsicElementAttributes {
    'poisson-tree': Host<DivOf<IntrinsicElementAttributes>, PoissonTreeVueProps>;
    'pt-random-vs-poisson': DivOf<IntrinsicElementAttributes>;
    'pt-dart-throwing': DivOf<IntrinsicElementAttributes>;
    'pt-grid-cell': DivOf<IntrinsicElementAttributes>;
    'pt-bridson-steps': DivOf<IntrinsicElementAttributes>;
    'pt-five-seeds': DivOf<IntrinsicElementAttributes>;
    'pt-voronoi': DivOf<IntrinsicElementAttributes>;
    'pt-spectrum': DivOf<IntrinsicElementAttributes>;
    'pt-tiling': DivOf<IntrinsicElementAttributes>;
    'pt-stipple': DivOf<IntrinsicElementAttributes> & { src?: string };
  }
}
// vue-tsc checks a custom element in an SFC template as a component (its native-element table
// above serves Vue's JSX only): GlobalComponents, in @vue/runtime-core, where Vue declares it.
declare module '@vue/runtime-core' {
  interface GlobalComponents {
    'poisson-tree': VueElement<PoissonTreeElement, PoissonTreeAttributes, (event: 'saturated', e: Event) => void>;
    'pt-random-vs-poisson': VueElement<RandomVsPoisson, {}>;
    'pt-dart-throwing': VueElement<DartThrowing, {}>;
    'pt-grid-cell': VueElement<GridCell, {}>;
    'pt-bridson-steps': VueElement<BridsonSteps, {}>;
    'pt-five-seeds': VueElement<FiveSeeds, {}>;
    'pt-voronoi': VueElement<Voronoi, {}>;
    'pt-spectrum': VueElement<Spectrum, {}>;
    'pt-tiling': VueElement<Tiling, {}>;
    'pt-stipple': VueElement<Stipple, { src?: string }>;
  }
}
declare module 'svelte/elements' {
  interface SvelteHTMLElements {
    'poisson-tree': Host<DivOf<SvelteHTMLElements>, PoissonTreeSvelteProps>;
    'pt-random-vs-poisson': DivOf<SvelteHTMLElements>;
    'pt-dart-throwing': DivOf<SvelteHTMLElements>;
    'pt-grid-cell': DivOf<SvelteHTMLElements>;
    'pt-bridson-steps': DivOf<SvelteHTMLElements>;
    'pt-five-seeds': DivOf<SvelteHTMLElements>;
    'pt-voronoi': DivOf<SvelteHTMLElements>;
    'pt-spectrum': DivOf<SvelteHTMLElements>;
    'pt-tiling': DivOf<SvelteHTMLElements>;
    'pt-stipple': DivOf<SvelteHTMLElements> & { src?: string };
  }
}
declare global {
  namespace JSX {
    interface IntrinsicElements {
      'poisson-tree': Host<DivOf<IntrinsicElements>, PoissonTreeJSXProps>;
    }
  }
}
