// The clearance along the path: a colour per point and a small plot under the view.

/** Red at contact, yellow at half the target clearance, green at the target and beyond. */
export function clearanceColour(distance, target) {
  const t = target > 0 ? Math.max(0, Math.min(1, distance / target)) : distance > 0 ? 1 : 0;
  return t < 0.5 ? [1, 2 * t, 0] : [2 - 2 * t, 0.8, 0];
}

/** Distance against path point, the target as a dashed line, the shown point as a cursor. */
export function drawClearancePlot(canvas, clearance, target, frame) {
  const g = canvas.getContext('2d');
  const w = canvas.width;
  const h = canvas.height;
  g.clearRect(0, 0, w, h);
  const top = Math.max(target * 1.5, ...clearance) || 1;
  const x = (k) => 40 + ((w - 50) * k) / Math.max(1, clearance.length - 1);
  const y = (d) => h - 15 - ((h - 25) * Math.max(0, d)) / top;
  g.strokeStyle = '#999';
  g.setLineDash([4, 4]);
  g.beginPath();
  g.moveTo(40, y(target));
  g.lineTo(w - 10, y(target));
  g.stroke();
  g.setLineDash([]);
  clearance.forEach((d, k) => {
    if (k === 0) return;
    const [r, gr, b] = clearanceColour(d, target);
    g.strokeStyle = `rgb(${255 * r}, ${255 * gr}, ${255 * b})`;
    g.beginPath();
    g.moveTo(x(k - 1), y(clearance[k - 1]));
    g.lineTo(x(k), y(d));
    g.stroke();
  });
  g.strokeStyle = '#000';
  g.beginPath();
  g.moveTo(x(frame), 5);
  g.lineTo(x(frame), h - 15);
  g.stroke();
  g.fillStyle = '#333';
  g.font = '11px sans-serif';
  g.fillText(top.toPrecision(2), 2, 14);
  g.fillText('0', 2, h - 15);
  g.fillText('clearance along the path (target dashed)', 45, h - 2);
}
