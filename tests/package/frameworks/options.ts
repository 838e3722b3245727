// Each entry's options type holds only what that entry runs; radius (or radii) is required.
import { Sampler, poissonDisc, type SamplerOptions } from 'poisson-tree';
import { Sampler as Slim, poissonDisc as slimDisc, type SlimOptions } from 'poisson-tree/slim';
import { Sampler as Variable, poissonDisc as variableDisc, type SamplerOptions as VariableOptions } from 'poisson-tree/variable';
import { fillInWorker, type FillResult } from 'poisson-tree/worker';

const raster = { data: [2, 3], cols: 2, rows: 1 };
export const main: SamplerOptions[] = [
  { width: 9, height: 9, radius: 1, wrap: true, scheme: 'dense', seed: 1n },
  { width: 9, height: 9, radius: 1, nonCrossing: true, tries: 5 },
];
export const every: VariableOptions[] = [
  { width: 9, height: 9, radius: 1, wrap: true, maximal: true, scheme: 'dense', seed: 1n },
  { width: 9, height: 9, radii: raster, wrap: true, maximal: true },
  { width: 9, height: 9, depth: 9, radius: 1 },
  { width: 9, height: 9, count: 5, polygon: [[[0, 0], [9, 0], [9, 9]]] },
];
export const slim: SlimOptions = { width: 9, height: 9, radius: 1, nonCrossing: true, scheme: 'dense', tries: 5 };
new Sampler(main[0]!).free();
new Variable({ width: 9, height: 9, radii: raster }).free();
new Slim(slim).free();
poissonDisc({ width: 9, height: 9, radius: 1 });
variableDisc(every[1]!);
// @ts-expect-error radii is poisson-tree/variable's (the main entry throws, naming it)
new Sampler({ width: 9, height: 9, radii: raster });
// @ts-expect-error maximal is poisson-tree/variable's
poissonDisc({ width: 9, height: 9, radius: 1, maximal: true });
// @ts-expect-error depth is poisson-tree/variable's
new Sampler({ width: 9, height: 9, depth: 9, radius: 1 });
slimDisc({ width: 9, height: 9, radius: 1 });
// @ts-expect-error radius (or radii) is required
new Sampler({ width: 9, height: 9 });
// @ts-expect-error radius is required in slim
new Slim({ width: 9, height: 9 });
// @ts-expect-error slim has no wrap
new Slim({ width: 9, height: 9, radius: 1, wrap: true });
// @ts-expect-error slim has no radii
new Slim({ width: 9, height: 9, radii: raster });
// @ts-expect-error slim has no maximal
slimDisc({ width: 9, height: 9, radius: 1, maximal: true });
// @ts-expect-error radius or radii, not both
new Variable({ width: 9, height: 9, radius: 1, radii: raster });
// @ts-expect-error a varying radius takes no nonCrossing
new Variable({ width: 9, height: 9, radii: raster, nonCrossing: true });
// @ts-expect-error a misspelt option
new Sampler({ width: 9, height: 9, radious: 1 });
// @ts-expect-error one argument: a seed, not a random generator (poisson-disk-sampling's rng)
new Sampler({ width: 9, height: 9, radius: 1 }, Math.random);
// The worker runs poisson-tree's sampler (one radius, wrap); its job options are the second argument.
const job = fillInWorker({ width: 9, height: 9, radius: 1, wrap: true, seed: 1 }, { onProgress: ({ points }) => points.toFixed(), stepPoints: 100, parents: true, signal: new AbortController().signal });
job.cancel();
export const set: Promise<FillResult> = job.then(({ positions, parents }) => ({ positions, parents }));
// @ts-expect-error no radii in the worker's sampler
fillInWorker({ width: 9, height: 9, radii: raster });
// @ts-expect-error no maximal in the worker's sampler
fillInWorker({ width: 9, height: 9, radius: 1, maximal: true });
// @ts-expect-error a job option goes in the second argument
fillInWorker({ width: 9, height: 9, radius: 1, onProgress: () => {} });
// @ts-expect-error a misspelt job option
fillInWorker({ width: 9, height: 9, radius: 1 }, { onprogress: () => {} });
