import { line } from './floor-draw.js';
onmessage = ({ data: { canvas, opts } }) => {
  const ctx = canvas.getContext('2d', opts);
  ctx.fillStyle = '#0d1117'; ctx.fillRect(0, 0, canvas.width, canvas.height);
  let i = 0;
  const tick = () => { line(ctx, canvas.width, canvas.height, i++); requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
};
