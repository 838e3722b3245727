/** One short line a frame, somewhere new: almost nothing to draw. */
export function line(ctx, w, h, i) {
  const x = (i * 37) % w, y = (i * 91) % h;
  ctx.strokeStyle = `hsl(${i % 360} 70% 60%)`;
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + 6, y + 4); ctx.stroke();
}
