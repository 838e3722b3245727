// poisson-tree/element: registers <poisson-tree> (importing this module has that side effect).
export { PoissonTreeElement } from './js/poisson-tree.js';
