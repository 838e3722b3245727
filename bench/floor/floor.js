// What a full-viewport canvas costs the main thread per frame when it draws almost nothing
// (one short line a frame), by how it is drawn: ?mode=main (2D context on the main thread, with
// ?opts= JSON context options) or ?mode=worker (transferControlToOffscreen, drawn in a worker).
// bench/floor.mjs reads Chromium's main-thread frames from a trace.
import { line } from './floor-draw.js';

const q = new URLSearchParams(location.search);
const mode = q.get('mode') ?? 'main';
const opts = JSON.parse(q.get('opts') ?? '{}');
const scale = Number(q.get('scale') ?? devicePixelRatio);
const canvas = document.querySelector('canvas');
const w = Math.round(innerWidth * scale), h = Math.round(innerHeight * scale);
if (mode === 'worker') {
  const off = canvas.transferControlToOffscreen();
  off.width = w; off.height = h;
  const worker = new Worker(new URL('floor-worker.js', import.meta.url), { type: 'module' });
  worker.postMessage({ canvas: off, opts }, [off]);
} else {
  canvas.width = w; canvas.height = h;
  const ctx = canvas.getContext('2d', opts);
  ctx.fillStyle = '#0d1117'; ctx.fillRect(0, 0, w, h);
  let i = 0;
  const tick = () => { line(ctx, w, h, i++); requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
}
