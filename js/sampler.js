// The `Sampler` class and `poissonDisc()`: the one file that calls the wasm exports and reads
// its state block. js/load.js loads the module (`init()` / `initSync()`); js/check.js checks
// every argument first; the core checks what only it can (ranges, the cell cap) and its errors,
// by code, are thrown here as Errors too. The wasm side (`JsSampler`, src/wasm.rs) takes plain
// numbers and returns addresses, so the .wasm carries no conversion machinery.
//
// The one rule for arrays: the getters (positions, parents, groups, active, traceCandidates)
// return copies the caller owns, so no kept, stale or written-to array can reach the sampler
// or another one. `views()` is the zero-copy path for frame loops (the elements use it): views
// over wasm memory, valid until the next call on any sampler, and read-only by contract.
//
// Nothing that passes the checks traps (src/wasm.rs): out of memory comes back as a code and
// is thrown here as an Error that says so; should the module trap anyway, that sampler is
// marked dead with a message saying why, and the module and other samplers go on.
//
// The wasm exports are called directly (js/wasm.js instantiates the module): `pt_x(ptr, ...)`
// for `JsSampler::x` (src/wasm.rs), the sampler being its address, `#ptr`.
import { memory, ready, source, wasm } from './load.js';
import { bool, count, fail, group, number, one, options, show, U32_MAX } from './check.js';
import { S, SLOTS } from '../pkg/state.js';

/** A sampler the program forgot: freed by the garbage collector. */
const forgotten = new FinalizationRegistry((ptr) => wasm.pt_free(ptr));

/** What `step()` did. */
export const StepKind = Object.freeze({ Done: 0, Accepted: 1, Retired: 2, Swept: 3, 0: 'Done', 1: 'Accepted', 2: 'Retired', 3: 'Swept' });

export const view = (Type, ptr, length) => new Type(memory.buffer, ptr, length);
export const oom = (what) => fail('out of memory:', `${what} needs ${wasm.pt_last_asked()} more bytes and wasm memory (${memory.buffer.byteLength} bytes) cannot grow; free samplers you no longer use, or use a larger radius`);
/** No seed: 64 bits from the platform's CSPRNG (what getrandom reads in browsers and node). */
const entropy = () => crypto.getRandomValues(new BigUint64Array(1))[0];
// src/error.rs `Error::message()`, by `pt_check` code (tests/errors.rs keeps them equal).
export const MESSAGES = [
  'width must be a finite number > 0',
  'height must be a finite number > 0',
  'radius must be a finite number from 1e-100 to 1e100',
  'tries must be an integer from 1 to 10000',
  'radius too small for this width and height: the grid would exceed its cap of cells of radius/sqrt(2) (8388608 by default)',
  'wrap needs width and height of at least 4 x radius (with radii, 4 x the largest radius)',
  'wrap is not in this build: poisson-tree/slim leaves it out to stay small; import "poisson-tree" for it',
  null, // 8, out of memory: pt_check allocates nothing, and oom() says it where it can happen
  'the radius raster must hold cols x rows finite numbers > 0 (cols, rows >= 1)',
  'radii is not in this build; import "poisson-tree/variable" for it (the variable radius is in its own entry)',
  'a variable radius works without nonCrossing, for now (either scheme)',
  null, // 12, maxRadius out of range: the raster gives it, so it cannot come
  'maximal works with one radius, in a build with it (in JS: poisson-tree/variable)',
];
/** A code's message with the values it is about: `width must be a finite number > 0 (got -1)`. */
export const said = (code, width, height, radius) => MESSAGES[code - 1] + (code < 4 ? ` (got ${show([width, height, radius][code - 1])})` : code === 5 || code === 6 ? ` (got ${width} x ${height}, radius ${radius})` : '');
/** `pt_check` codes the wrapper throws itself or words for a raster (js/radii.js). */
export const UNSUPPORTED = 11, NOT_BUILT = 10, MAXIMAL = 13, TOO_MANY_CELLS = 5;

/**
 * `new Sampler({ width, height, radius, tries = 30, seed, scheme = "classic", nonCrossing = false, wrap = false, maximal = false })`,
 * or with `radii` (see `raster()`) in place of `radius`: a radius that varies over the domain.
 * Call `free()` when done with it (or use `using`): its memory lives in the wasm module.
 */
export class Sampler {
  /** The Rust object's address; 0 once freed (or dropped after a trap). */
  #ptr = 0;
  /** Why the sampler cannot be used: freed, or trapped. */
  #dead = 'was freed (free() was called): make a new Sampler';

  constructor(o, ...more) {
    one('Sampler', [o, ...more]);
    ready();
    const { width, height, radius, radii, tries, seed, dense, nonCrossing, wrap, maximal } = options(o);
    const variable = radii !== undefined;
    if (variable) {
      if (nonCrossing) throw new Error(MESSAGES[UNSUPPORTED - 1]);
      if (maximal) throw new Error(MESSAGES[MAXIMAL - 1]);
      // Only "poisson-tree/variable" provides it (its own .wasm and js/radii.js).
      if (!source.radii || typeof wasm.pt_buffer !== 'function') throw new Error(MESSAGES[NOT_BUILT - 1]);
      this.#ptr = source.radii(wasm, radii, width, height, tries, seed ?? entropy(), wrap, dense ? 1 : 0);
    } else {
      const code = wasm.pt_check(width, height, radius, tries, wrap, maximal);
      if (code) throw new Error(said(code, width, height, radius));
      // 0: out of memory (src/wasm.rs `pt_create` allocates nothing that can fail unchecked).
      this.#ptr = wasm.pt_create(width, height, tries, seed ?? entropy(), dense ? 1 : 0, nonCrossing, wrap, maximal, radius) || oom('a sampler of this width, height and radius');
    }
    forgotten.register(this, this.#ptr, this);
  }

  // u32 results come back as i32 (`>>> 0`); addresses too, which pass 2^31 in a large memory.
  /** One iteration; see `lastIndex` for the point it accepted or retired. */
  step() { return this.#call('step') >>> 0; }
  /** Step until `n` more points were accepted (or done); returns how many were. */
  stepPoints(n) { return this.#call('step_points', count(n, 'n')) >>> 0; }
  /** Run up to `n` iterations (or until done); returns how many points were accepted. */
  stepIterations(n) { return this.#call('step_iterations', count(n, 'n')) >>> 0; }
  /** Step until done; returns how many points were accepted. */
  fill() { return this.#call('fill') >>> 0; }
  /** Forget every point; same options, the generator continues. */
  reset() { this.#call('reset'); }

  /**
   * Place a seed: `{ placed: true, index }`, `{ placed: false, reason: "outOfBounds" }` or
   * `{ placed: false, reason: "tooClose", conflict }`. NaN counts as out of bounds. With
   * `parent` (an earlier point's index), the point is that one's child: how a set is carried to
   * another sampler (a canvas to its new size) with its tree.
   */
  addSeed(x, y, g, parent) {
    const p = parent === undefined ? U32_MAX : Number.isInteger(parent) && parent >= 0 && parent < this.length ? parent : fail('parent', `must be the index of an earlier point (there are ${this.length})`, parent);
    const code = this.#call('add_seed', number(x, 'x'), number(y, 'y'), group(g), p);
    if (code >= 0) return { placed: true, index: code };
    if (code === -1) return { placed: false, reason: 'outOfBounds' };
    return { placed: false, reason: 'tooClose', conflict: -2 - code };
  }

  /** Index of the point nearest to `(x, y)`, or -1 when there are none. */
  nearest(x, y) { return this.#call('nearest', number(x, 'x'), number(y, 'y')); }

  /**
   * For each pixel of a `cols × rows` raster over the domain (pixel centres), the index of the
   * nearest point, row by row: a Voronoi map, written into `out` (a Uint32Array of
   * `cols * rows`); 0xFFFFFFFF where there are no points.
   */
  nearestMap(cols, rows, out) {
    const c = count(cols, 'cols'), r = count(rows, 'rows');
    if (!(out instanceof Uint32Array) || c === 0 || r === 0 || c * r !== out.length) fail('out', `must be a Uint32Array of cols * rows = ${c * r} (cols, rows >= 1)`, out?.length ?? out);
    // Bounded work (about a second at the cap), and a buffer of the caller's: one in wasm memory
    // may be the sampler's own array, which the map would overwrite.
    if (c * r > 16777216) fail('nearestMap', `maps at most 4096 x 4096 pixels a call: map tiles (got ${c} x ${r})`);
    if (out.buffer === memory.buffer) fail('out', 'must not be a view of wasm memory: pass a new Uint32Array');
    // 4096 pixels a call (src/wasm.rs SPAN): the wasm side never holds more.
    for (let j = 0; j < r; j++) {
      for (let i = 0; i < c; i += 4096) {
        const at = this.#call('nearest_span', j, i, Math.min(4096, c - i), c, r) >>> 0 || oom('nearestMap()');
        out.set(view(Uint32Array, at, Math.min(4096, c - i)), j * c + i);
      }
    }
  }

  /** Turn the trace of `step()` on or off. */
  setTracing(on) { this.#call('set_tracing', bool(on, 'on')) || oom('setTracing()'); }

  /**
   * Zero-copy: `{ positions, parents, groups, active }` as views over wasm memory, for a frame
   * loop that reads the new slice each frame. Valid until the next call on any sampler (a call
   * that allocates may move or detach them); read them, never write them.
   */
  views() {
    const s = this.#state();
    return {
      positions: view(Float64Array, s[S.positionsAt], 2 * s[S.length]),
      // -1 (NO_PARENT, 0xFFFFFFFF) for seeds, through an Int32Array.
      parents: view(Int32Array, s[S.parentsAt], s[S.length]),
      groups: view(Uint32Array, s[S.groupsAt], s[S.length]),
      active: view(Uint32Array, s[S.activeAt], s[S.activeLength]),
      // Each point's radius, with `radii`; null with one radius.
      radii: s[S.radiiAt] ? view(Float64Array, s[S.radiiAt], s[S.length]) : null,
    };
  }

  // The state block by slot, named by the table generated from src/wasm/state.rs (pkg/state.js;
  // index here against its name there). The getters are documented in sampler.d.ts.
  get positions() { return this.views().positions.slice(); }
  get parents() { return this.views().parents.slice(); }
  get groups() { return this.views().groups.slice(); }
  get active() { return this.views().active.slice(); }
  get traceCandidates() { const s = this.#state(); return view(Float64Array, s[S.traceAt], s[S.traceLength]).slice(); }
  get length() { return this.#state()[S.length]; }
  get lastIndex() { return this.#state()[S.lastIndex]; }
  get isDone() { return this.#state()[S.isDone] === 1; }
  get iterations() { return this.#state()[S.iterations]; }
  get traceActive() { return this.#state()[S.traceActive]; }
  get tracing() { return this.#state()[S.tracing] === 1; }
  get memoryBytes() { return this.#state()[S.memoryBytes]; }
  get width() { return this.#state()[S.width]; }
  get height() { return this.#state()[S.height]; }
  get radius() { return this.#state()[S.radius]; }
  get tries() { return this.#state()[S.tries]; }
  get scheme() { return this.#state()[S.dense] === 1 ? 'dense' : 'classic'; }
  get nonCrossing() { return this.#state()[S.nonCrossing] === 1; }
  /** Whether the domain is a torus (the `wrap` option): the set tiles every width and height. */
  get wrap() { return this.#state()[S.wrap] === 1; }
  /** Each point's radius (a copy), with the `radii` option; null with one `radius`. */
  get radii() { return this.views().radii?.slice() ?? null; }
  /** The largest radius: `radius`, or the raster's largest with `radii` (`radius` is its smallest). */
  get maxRadius() { return this.#state()[S.maxRadius]; }
  /** Whether the set is made maximal (the `maximal` option): once Bridson is done, a pass fills every gap where a point still fits. */
  get maximal() { return this.#state()[S.maximal] === 1; }
  get cellSize() { return this.#state()[S.cellSize]; }
  get gridCols() { return this.#state()[S.gridCols]; }
  get gridRows() { return this.#state()[S.gridRows]; }

  /** The state block (src/wasm/state.rs `State`), refreshed: one wasm call per read. */
  #state() { return view(Float64Array, this.#call('state') >>> 0, SLOTS); }

  /**
   * `pt_<method>(ptr, ...args)`, or a clear error: once `free()` has run, or once the module
   * trapped in this sampler. A trap can leave the sampler half-way through a change (and its
   * memory was written to by someone, as the only way to trap is a write through a view), so it
   * is dropped here, its wasm memory given up, not freed; the module and other samplers go on.
   */
  #call(method, ...args) {
    const ptr = this.#ptr || fail('Sampler', this.#dead);
    try {
      return wasm[`pt_${method}`](ptr, ...args);
    } catch (e) {
      if (!(e instanceof WebAssembly.RuntimeError)) throw e;
      this.#ptr = 0;
      forgotten.unregister(this); // nor by the collector: freeing corrupt arrays could trap
      this.#dead = `is unusable: the wasm module trapped in ${method}() (${e.message}); make a new Sampler`;
      throw new Error(`Sampler ${this.#dead}`, { cause: e });
    }
  }

  /** Release the sampler's wasm memory. Idempotent; any other use afterwards throws. */
  free() {
    const ptr = this.#ptr;
    this.#ptr = 0;
    if (ptr) {
      forgotten.unregister(this);
      wasm.pt_free(ptr);
    }
  }
}
if (Symbol.dispose) Sampler.prototype[Symbol.dispose] = Sampler.prototype.free;

/**
 * The whole set in one call: the same options as `Sampler`, filled, returned as a fresh
 * `Float64Array` `[x0, y0, x1, y1, …]` that the caller owns (a copy: no `free()`, no views).
 */
export function poissonDisc(options, ...more) {
  one('poissonDisc', [options, ...more]);
  const s = new Sampler(options);
  try {
    s.fill();
    return s.positions; // a copy already
  } finally {
    s.free();
  }
}
