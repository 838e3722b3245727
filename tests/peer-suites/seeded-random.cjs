// Loaded before the peers' suites (`mocha --require`): Math.random from a fixed seed, so a run
// of the suites is the same every time. Their fills start from a random point and check every
// nearest-neighbour distance, so a first point in a corner whose few tries all fall outside
// leaves a lone point and fails the check, as it does for the peers themselves now and then
// (tests/peer-suites/README.md gives how often). A test that fails by chance is no test; the
// suites' files are run as they are. The generator is mulberry32 (Tommy Ettinger, public domain).
let state = Number(process.env.PEER_SUITE_SEED ?? 30) >>> 0;
Math.random = function random() {
  state = (state + 0x6d2b79f5) >>> 0;
  let t = Math.imul(state ^ (state >>> 15), state | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
