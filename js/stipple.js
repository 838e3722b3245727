// poisson-tree/stipple: registers <pt-stipple> (a picture stippled by a variable-radius
// Poisson-disc set, growing live) when imported in a browser. It uses "poisson-tree/variable",
// so a page with it loads that entry's sampler; on a server importing it registers nothing.
import { define as register } from './core/base.js';
import { Stipple, scene } from './explain/stipple.js';

export { Stipple, scene };

/** Register <pt-stipple> if it is not yet registered (importing already does, where it can). */
export function define() {
  register('pt-stipple', Stipple);
}
define();
