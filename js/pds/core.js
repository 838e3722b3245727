// poisson-tree/pds's sampler: poisson-tree's, its wasm built with the 3-D box (`depth`) as well,
// so that poisson-disk-sampling's fixed density runs on the wasm core in 3-D as in 2-D. Its own
// wasm inlined (tools/build-pkg.sh; what the box costs: docs/performance.md, Size), since the
// 3-D driver would take "poisson-tree" past its budget and poisson-tree/variable's shapes and
// variable radius are more than this entry needs.
import BYTES, { ROT } from '../../pkg/poisson_tree_pds_bytes.js';
import { inlined, provide } from '../load.js';
import { create as dims } from '../dims.js';

provide({ ...inlined(BYTES, ROT), dims });

export { Sampler } from '../sampler.js';
