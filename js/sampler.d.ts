// Types of the sampler's public JS API (js/sampler.js): "poisson-tree" and "poisson-tree/variable"
// (the same) take `SamplerOptions`, "poisson-tree/slim" `SlimOptions` (slim.d.ts); each entry's
// options type holds only what that entry runs.

/**
 * The instances of the global class `K` where the project's lib declares it (the DOM lib, or
 * node's types), else none: so a node project without the DOM lib loads these types, its
 * skipLibCheck off.
 */
type Global<K extends string> = typeof globalThis extends { [P in K]: { prototype: infer T } } ? T : never;
/** `WebAssembly.K`'s instances, where the lib has it. */
type Wasm<K extends string> = typeof globalThis extends { WebAssembly: { [P in K]: { prototype: infer T } } } ? T : never;
/** What an image element, a canvas or a bitmap is, where the DOM lib is loaded. */
type ImageSource = Global<'HTMLImageElement'> | Global<'HTMLCanvasElement'> | Global<'HTMLVideoElement'> | Global<'ImageBitmap'> | Global<'OffscreenCanvas'>;

/** Where a .wasm can come from: a URL, a fetch `Response`, bytes, or a compiled module. */
export type InitInput = string | Global<'URL'> | Global<'Request'> | Global<'Response'> | ArrayBuffer | ArrayBufferView | Wasm<'Module'>;
export type SyncInitInput = ArrayBuffer | ArrayBufferView | Wasm<'Module'>;
/** The wasm module's exports (its memory included); the `Sampler` class is the API to use. */
export type InitOutput = { readonly [name: string]: unknown } & { readonly memory: Wasm<'Memory'> };

/**
 * Compile and instantiate the wasm, once (later calls resolve to the same exports). Optional
 * with "poisson-tree" (the bytes are inlined; this compiles them off the main thread); needed
 * once in a browser with "poisson-tree/slim", which fetches `poisson_tree_bg.wasm` beside
 * itself, or `input` (a CDN URL, say).
 */
export default function init(input?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;

/** The same, synchronously: no argument where the entry has the bytes, or `initSync({ module: bytes })`. */
export function initSync(input?: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * A radius that varies over the domain, stretched over it:
 * `{ data, cols, rows }`, radii row-major (`data[row * cols + col]`), or `{ image, min, max,
 * gamma }`: dark pixels get `min`, light ones `max`, `r = min + (max - min) * luminance^gamma`
 * (transparent counts as white). Every two points are at least `max(r(p), r(q))` apart.
 */
export type Radii =
  | { data: Float32Array | Float64Array | number[]; cols: number; rows: number }
  | { image: Global<'ImageData'> | { data: Uint8ClampedArray | Uint8Array; width: number; height: number }; min: number; max: number; gamma?: number };

/** The options every entry takes. */
interface CommonOptions {
  width: number;
  height: number;
  /** Candidates per active point, 1 to 10000. Default 30. */
  tries?: number;
  /** Integer up to 2^53, or a BigInt up to 2^64 - 1. Default: crypto.getRandomValues. */
  seed?: number | bigint | null;
  /** "classic" (Bridson, area-uniform annulus) or "dense" (Roberts, stateful angle). Default "classic". */
  scheme?: 'classic' | 'dense';
}
/** One radius: the smallest distance between points. */
interface OneRadius {
  radius: number;
  radii?: undefined;
  /** Reject classic candidates whose edge to the parent would cross an existing edge. */
  nonCrossing?: boolean;
  depth?: undefined;
}
/** A radius that varies over the domain, instead of `radius`: either scheme (dense packs more points), no nonCrossing. */
interface VaryingRadius {
  radii: Radii;
  radius?: undefined;
  nonCrossing?: false;
  depth?: undefined;
}
/**
 * "poisson-tree/variable" only: a box in 3-D, `[0, width) × [0, height) × [0, depth)`. Positions
 * are `[x, y, z]` (point i at `3i, 3i + 1, 3i + 2`), `addSeed(x, y, z, group, parent)`, and
 * `radius`, `tries`, `seed`, `scheme` and `wrap` (the torus in all three axes, every side at
 * least 4 × radius) mean what they mean in the plane, and `nearest(x, y, z)` finds the nearest
 * point. The plane's `nonCrossing`, `maximal`, `radii`, `polygon`, `mask`, `count`,
 * `nearestMap` and tracing are refused.
 */
interface InDepth {
  depth: number;
  radius: number;
  radii?: undefined;
  nonCrossing?: false;
  maximal?: false;
  polygon?: undefined;
  mask?: undefined;
  count?: undefined;
}
/**
 * `new Sampler(options)` of "poisson-tree" (and "poisson-tree/variable", the same): `radius`,
 * or `radii` in its place; `wrap` and `maximal`.
 */
/**
 * "poisson-tree/variable" only: exactly `count` points, spread as a Poisson-disc set of that
 * density (a dense, maximal fill thinned to the count), in the domain or its `polygon`/`mask`.
 * Without `radius` the radius is picked from the count and the area (`radius` reads it after);
 * with one, the points are at least that far apart, or an Error says the count does not fit.
 * The sampler is done: `fill()` and the steps add no point past the count.
 */
interface ExactCount {
  count: number;
  radius?: number;
  radii?: undefined;
  nonCrossing?: false;
  depth?: undefined;
}
export type SamplerOptions = CommonOptions & (OneRadius | VaryingRadius | ExactCount | InDepth) & {
  /**
   * Make the domain a torus: distances wrap across the edges, so the set tiles seamlessly when
   * repeated every width and height. Width and height must each be at least 4 × radius (with
   * `radii`, the largest). The non-crossing rule does not apply under wrap; an edge across a
   * seam goes the short way round.
   */
  wrap?: boolean;
  /**
   * Make the set maximal: once Bridson is done, a gap-filling pass plants a seed (group 0) wherever
   * another point would still fit, so every spot of the domain ends within `radius` of a sample.
   * With `radii`, under the pair rule: no spot `x` is left with `|x − q| ≥ max(r(x), r(q))` for
   * every point `q`. With `wrap`, on the torus; with a shape, inside it.
   */
  maximal?: boolean;
  /**
   * "poisson-tree/variable" only: fill only the inside of polygons, by the even-odd rule, each
   * piece seeded automatically when the sampler starts empty. Rings as GeoJSON writes them (the
   * outer ring, then its holes; closed or not; either winding), a list of such polygons (a
   * MultiPolygon), or a GeoJSON Polygon/MultiPolygon geometry or Feature. Coordinates in the
   * domain, `[0, width] × [0, height]`. Not with `wrap`; with `maximal`, no spot of the inside
   * stays farther than `radius` from a sample.
   */
  polygon?: Shape;
  /**
   * "poisson-tree/variable" only: fill only where a raster stretched over the domain reaches
   * `threshold`: `{ data, cols, rows, threshold = 1 }` (0..255 values, row 0 at y = 0) or
   * `{ image, threshold = 128 }` (an ImageData or image element; inside where opaque and dark).
   */
  mask?: Mask;
};
/** A polygon's rings, or polygons, or a GeoJSON geometry of either (see `polygon`). */
export type Shape =
  | number[][][]
  | number[][][][]
  | { type: 'Polygon'; coordinates: number[][][] }
  | { type: 'MultiPolygon'; coordinates: number[][][][] }
  | { type: 'Feature'; geometry: { type: 'Polygon'; coordinates: number[][][] } | { type: 'MultiPolygon'; coordinates: number[][][][] } };
/** A mask (see `mask`). */
export type Mask =
  | { data: ArrayLike<number>; cols: number; rows: number; threshold?: number }
  | { image: Global<'ImageData'> | ImageSource | { data: Uint8ClampedArray | Uint8Array; width: number; height: number }; threshold?: number };
/** `new Sampler(options)` of "poisson-tree/slim": one radius, both schemes, no `wrap`, `radii` or `maximal`. */
export interface SlimOptions extends CommonOptions {
  radius: number;
  /** Reject classic candidates whose edge to the parent would cross an existing edge. */
  nonCrossing?: boolean;
}
/**
 * `new Sampler(options)` of "poisson-tree": slim's and `wrap`. The modes beyond them (`radii`,
 * `maximal`, `polygon`, `mask`, `count`, `depth`) are "poisson-tree/variable"'s
 * ({@link SamplerOptions}): this entry throws an Error naming that entry for each.
 */
export interface MainOptions extends SlimOptions {
  /** As {@link SamplerOptions}'s `wrap`: the domain a torus, the set tiling. */
  wrap?: boolean;
  radii?: undefined;
  maximal?: false;
  polygon?: undefined;
  mask?: undefined;
  count?: undefined;
  depth?: undefined;
}

/**
 * The whole set in one call: `poissonDisc({ width, height, radius, seed })` fills a sampler
 * and returns its positions `[x0, y0, x1, y1, …]` (with `depth`, `[x0, y0, z0, …]`) as a fresh
 * array the caller owns (no `free`).
 */
export function poissonDisc(options: SamplerOptions): Float64Array;

/** What `addSeed` returns. */
export type SeedResult =
  | { placed: true; index: number }
  | { placed: false; reason: 'outOfBounds' | 'outsideShape' }
  | { placed: false; reason: 'tooClose'; conflict: number };

/** What `step()` did: `0` done, `1` a point accepted, `2` an active point retired. */
export enum StepKind {
  /** Nothing is active: saturated until a seed is added. */
  Done = 0,
  /** A point was accepted; its index is `lastIndex`. */
  Accepted = 1,
  /** An active point retired; its index is `lastIndex`. */
  Retired = 2,
  /** With `radii` or `maximal`: a step of the gap pass found no gap yet; keep stepping. */
  Swept = 3,
}

/**
 * An incremental Bridson sampler over `[0, width) × [0, height)`, in wasm memory: call `free()`
 * when done (or `using s = new Sampler(...)`). Only the options' own properties are read, and an
 * unknown option name throws.
 *
 * The array getters return copies the caller owns: keep them, write to them, nothing reaches the
 * sampler. `positions[2i], positions[2i+1]` is point i; `parents[i]` is -1 for seeds. Read a
 * getter once into a local (each read copies). `views()` is the zero-copy path for frame loops.
 *
 * A sampler takes all the memory it can ever need when it is made, so only the constructor,
 * `setTracing(true)` and `nearestMap` can run out of memory; they throw an `Error` that says so
 * and change nothing. Each entry's `Sampler` extends this with its own options.
 */
export declare abstract class SamplerBase {
  /** Release the wasm memory; idempotent. Any other use afterwards throws `Sampler was freed`. */
  free(): void;
  /** `using s = new Sampler(…)` frees it at the end of the block (where the runtime has `Symbol.dispose`). */
  [Symbol.dispose](): void;
  /** One iteration; see `lastIndex` for the point it accepted or retired. */
  step(): StepKind;
  /** Step until `n` more points were accepted (or done); returns how many were. `Infinity`: no limit. */
  stepPoints(n: number): number;
  /** Run up to `n` iterations (or until done); returns how many points were accepted. */
  stepIterations(n: number): number;
  /** Step until done; returns how many points were accepted. */
  fill(): number;
  /** Forget every point; same options, the generator continues. */
  reset(): void;
  /**
   * Place a seed: `{ placed: true, index }`, or `{ placed: false, reason: "outOfBounds" }`, or
   * `{ placed: false, reason: "tooClose", conflict }`. `NaN` counts as out of bounds. With
   * `parent` (an earlier point's index) the point becomes its child: how a set is carried to
   * another sampler with its tree.
   */
  addSeed(x: number, y: number, group?: number, parent?: number): SeedResult;
  /** In 3-D (`depth`): a seed at `(x, y, z)`, the same way. */
  addSeed(x: number, y: number, z: number, group?: number, parent?: number): SeedResult;
  /** Index of the point nearest to `(x, y)`, or -1 when there are none. */
  nearest(x: number, y: number): number;
  /** In 3-D (`depth`): the point nearest to `(x, y, z)`. */
  nearest(x: number, y: number, z: number): number;
  /**
   * For each pixel of a `cols × rows` raster over the domain (pixel centres), the index of the
   * nearest point, row by row, into `out` (`cols * rows` long); `0xFFFFFFFF` where there are
   * no points: a Voronoi map.
   */
  /** At most 4096 × 4096 pixels a call; `out` must be the caller's own array, not a view of wasm memory. */
  nearestMap(cols: number, rows: number, out: Uint32Array): void;
  /** Turn the trace of `step()` on or off (off by default; costs nothing when off). */
  setTracing(on: boolean): void;
  /**
   * Zero-copy views over wasm memory, for a frame loop: valid until the next call on any sampler
   * (one that allocates may move them), and read-only by contract (a write corrupts the sampler).
   */
  views(): { positions: Float64Array; parents: Int32Array; groups: Uint32Array; active: Uint32Array; radii: Float64Array | null };
  /** Positions `[x0, y0, x1, y1, …]` (in 3-D `[x0, y0, z0, x1, …]`): a copy. */
  readonly positions: Float64Array;
  /** Parent of each point, -1 for seeds: a copy. */
  readonly parents: Int32Array;
  /** Group of each point: a copy. */
  readonly groups: Uint32Array;
  /** The active list (point indices): a copy. */
  readonly active: Uint32Array;
  /**
   * The candidates of the last traced `step()`, 4 numbers each: `x, y, outcome, other`, with
   * outcome 0 accepted, 1 out of bounds, 2 too close (other = that point), 3 crosses (other =
   * the child end of the crossed edge); other is -1 when unused. A copy.
   */
  readonly traceCandidates: Float64Array;
  /** Number of points. */
  readonly length: number;
  /** The point the last `step()` accepted or retired; -1 after `Done` or before any step. */
  readonly lastIndex: number;
  /** True when nothing is active and there are points. */
  readonly isDone: boolean;
  /** Iterations (accepting or retiring steps) since construction or `reset()`. */
  readonly iterations: number;
  /** Domain width. */
  readonly width: number;
  /** Domain height. */
  readonly height: number;
  /** The box's depth in 3-D (`depth`); 0 in the plane. */
  readonly depth: number;
  /** Minimum distance (with `radii`, the smallest radius). */
  readonly radius: number;
  /** The largest radius (`radius`, or the raster's largest with `radii`). */
  readonly maxRadius: number;
  /** Each point's radius with `radii` (a copy); null with one `radius`. */
  readonly radii: Float64Array | null;
  /** Candidates per active point. */
  readonly tries: number;
  /** `"classic"` or `"dense"`. */
  readonly scheme: 'classic' | 'dense';
  /** Whether crossing edges are rejected. */
  readonly nonCrossing: boolean;
  /** Whether the domain is a torus (`wrap`). */
  readonly wrap: boolean;
  /** Whether the set is made maximal (`maximal`). */
  readonly maximal: boolean;
  /** Grid cell side, `radius / √2`. */
  readonly cellSize: number;
  /** Grid columns. */
  readonly gridCols: number;
  /** Grid rows. */
  readonly gridRows: number;
  /** Bytes held by the grid and point arrays. */
  readonly memoryBytes: number;
  /** Whether `step()` records a trace. */
  readonly tracing: boolean;
  /** The active point the last traced `step()` picked; -1 for none (or the automatic seed). */
  readonly traceActive: number;
}

/** The sampler of "poisson-tree" and "poisson-tree/variable". */
export declare class Sampler extends SamplerBase {
  /** `new Sampler({ width, height, radius, tries = 30, seed, scheme = "classic", nonCrossing = false, wrap = false, maximal = false })`, or `radii` for `radius`. */
  constructor(options: SamplerOptions);
}

// `Symbol.dispose` declared here as well as in TypeScript's esnext.disposable lib (and
// @types/node), so that a project whose lib is es2022 or older, with skipLibCheck off, still
// accepts these types (was: TS2550 in sampler.d.ts). The declarations merge.
declare global {
  interface SymbolConstructor {
    readonly dispose: unique symbol;
  }
}
