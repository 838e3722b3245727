// The drop-ins' types in a CommonJS file, as @types/poisson-disk-sampling users write it:
// `import X = require(...)` of an `export =` declaration (tsc --module node16).
import PoissonDiskSampling = require('poisson-tree/pds');
import FastPoissonDiskSampling = require('poisson-tree/f2d');

const options: PoissonDiskSampling.Options = { shape: [10, 10, 10], minDistance: 2 };
const pds: PoissonDiskSampling = new PoissonDiskSampling(options, () => 0.5);
const point: PoissonDiskSampling.Point | null = pds.addPoint([1, 2, 3]);
const f2d: FastPoissonDiskSampling = new FastPoissonDiskSampling({ shape: [10, 10], minDistance: 1, tries: 3 });
// @ts-expect-error: the options need minDistance (or radius)
new PoissonDiskSampling({ shape: [10, 10] });
// @ts-expect-error: the second argument is a generator, not a seed
new PoissonDiskSampling(options, 42);
export const n: number = pds.fill().length + (point ? 1 : 0) + f2d.fill().length + f2d.getAllPoints().length;
