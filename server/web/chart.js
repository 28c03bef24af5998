// A small SVG line-chart maker: stacked panels sharing one x axis, nice
// ticks, event lines, a legend and a hover readout. No dependencies.

const NS = 'http://www.w3.org/2000/svg';

function el(name, attrs = {}, text) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// Round steps of 1, 2 or 5 times a power of ten covering [lo, hi] in about `count` ticks.
export function niceTicks(lo, hi, count = 6) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return { lo: 0, hi: 1, step: 0.2, ticks: [0, 0.2, 0.4, 0.6, 0.8, 1] };
  if (hi - lo < 1e-9) {
    const pad = Math.abs(hi) > 1 ? Math.abs(hi) * 0.05 : 1;
    lo -= pad;
    hi += pad;
  }
  const raw = (hi - lo) / Math.max(1, count);
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / mag;
  const step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 2.5 ? 2.5 : f <= 5 ? 5 : 10) * mag;
  const nlo = Math.floor(lo / step + 1e-9) * step;
  const nhi = Math.ceil(hi / step - 1e-9) * step;
  const ticks = [];
  for (let v = nlo; v <= nhi + step * 1e-6; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { lo: nlo, hi: nhi, step, ticks };
}

function tickLabel(v, step) {
  const decimals = Math.max(0, Math.min(4, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toLocaleString('en-US', { minimumFractionDigits: decimals, maximumFractionDigits: decimals });
}

function extent(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
  return [lo, hi];
}

// Linear interpolation of y at x on points sorted by x; null outside them.
function yAt(points, x) {
  if (!points.length || x < points[0][0] || x > points[points.length - 1][0]) return null;
  for (let i = 1; i < points.length; i++) {
    const [x0, y0] = points[i - 1], [x1, y1] = points[i];
    if (x <= x1) return x1 === x0 ? y1 : y0 + ((y1 - y0) * (x - x0)) / (x1 - x0);
  }
  return points[points.length - 1][1];
}

/**
 * spec = {
 *   title, width, x: {label, min, max, format},
 *   panels: [{height, y: {label, min, max, zero}, series: [{label, color, dash, points, markers, group}]}],
 *   events: [{x, label, color}],
 *   legend: [{label, color, dash, marker}],
 * }
 * Returns an <svg> element.
 */
export function lineChart(spec) {
  const width = spec.width || 760;
  const margin = { left: 70, right: 30, top: 34, bottom: 46 };
  const gap = 22;
  const events = spec.events || [];
  const plotW = width - margin.left - margin.right;

  // x scale over all series and events
  const allX = [];
  for (const p of spec.panels) for (const s of p.series) for (const pt of s.points) allX.push(pt[0]);
  for (const e of events) allX.push(e.x);
  let [xlo, xhi] = extent(allX);
  if (spec.x.min !== undefined) xlo = spec.x.min;
  if (spec.x.max !== undefined) xhi = spec.x.max;
  const xt = niceTicks(xlo, xhi, Math.max(4, Math.round(plotW / 80)));
  const sx = (x) => margin.left + ((x - xt.lo) / (xt.hi - xt.lo)) * plotW;

  // legend items left to right, wrapping onto more rows when they do not fit
  const legendItems = [];
  let lx = margin.left, ly = 14;
  for (const item of spec.legend || []) {
    const w = 32 + item.label.length * 6.4;
    if (lx + w > width - margin.right + 20 && lx > margin.left) {
      lx = margin.left;
      ly += 18;
    }
    legendItems.push({ item, x: lx, y: ly });
    lx += w;
  }
  const labels = layoutEventLabels(events, sx, margin.left, margin.left + plotW);
  const eventBand = events.length ? 14 * labels.levels + 4 : 0;
  const top = margin.top + (ly - 14) + eventBand;
  const heights = spec.panels.map((p) => p.height || 150);
  const height = top + heights.reduce((a, b) => a + b, 0) + gap * (heights.length - 1) + margin.bottom;

  const svg = el('svg', {
    viewBox: `0 0 ${width} ${height}`,
    width: '100%',
    class: 'chart',
    role: 'img',
    'aria-label': spec.title || 'chart',
  });
  if (spec.title) svg.appendChild(el('title', {}, spec.title));

  // legend
  const legend = el('g', { class: 'legend' });
  for (const { item, x, y } of legendItems) {
    const g = el('g', { transform: `translate(${x},${y})` });
    if (item.marker) g.appendChild(el('circle', { cx: 9, cy: 0, r: 3.5, fill: item.color }));
    g.appendChild(el('line', { x1: 0, y1: 0, x2: 18, y2: 0, stroke: item.color, 'stroke-width': 2.2, 'stroke-dasharray': item.dash }));
    g.appendChild(el('text', { x: 23, y: 4 }, item.label));
    legend.appendChild(g);
  }
  svg.appendChild(legend);

  const panels = [];
  let y0 = top;
  spec.panels.forEach((panel, pi) => {
    const h = heights[pi];
    const allY = [];
    for (const s of panel.series) for (const pt of s.points) allY.push(pt[1]);
    let [ylo, yhi] = extent(allY);
    if (panel.y.zero) { ylo = Math.min(0, ylo); yhi = Math.max(0, yhi); }
    if (panel.y.min !== undefined) ylo = panel.y.min;
    if (panel.y.max !== undefined) yhi = panel.y.max;
    const yt = niceTicks(ylo, yhi, Math.max(3, Math.round(h / 40)));
    const sy = (y) => y0 + h - ((y - yt.lo) / (yt.hi - yt.lo)) * h;
    const g = el('g', { class: 'panel', 'data-panel': panel.y.label });

    // grid and y ticks
    for (const t of yt.ticks) {
      const y = sy(t);
      g.appendChild(el('line', { x1: margin.left, x2: margin.left + plotW, y1: y, y2: y, class: 'grid' }));
      g.appendChild(el('text', { x: margin.left - 6, y: y + 4, class: 'tick', 'text-anchor': 'end' }, tickLabel(t, yt.step)));
    }
    for (const t of xt.ticks) {
      const x = sx(t);
      g.appendChild(el('line', { x1: x, x2: x, y1: y0, y2: y0 + h, class: 'grid' }));
    }
    g.appendChild(el('rect', { x: margin.left, y: y0, width: plotW, height: h, class: 'frame' }));
    const ylab = el('text', { class: 'axis-label', 'text-anchor': 'middle', transform: `translate(16,${y0 + h / 2}) rotate(-90)` }, panel.y.label);
    g.appendChild(ylab);

    // clip the data to the plot
    const clipId = `clip-${Math.random().toString(36).slice(2)}`;
    const clip = el('clipPath', { id: clipId });
    clip.appendChild(el('rect', { x: margin.left - 4, y: y0 - 4, width: plotW + 8, height: h + 8 }));
    g.appendChild(clip);
    const data = el('g', { 'clip-path': `url(#${clipId})` });
    for (const s of panel.series) {
      if (!s.points.length) continue;
      const d = s.points.map((p, i) => `${i ? 'L' : 'M'}${sx(p[0]).toFixed(1)},${sy(p[1]).toFixed(1)}`).join('');
      data.appendChild(el('path', {
        d, class: 'series', fill: 'none', stroke: s.color, 'stroke-width': s.width || 2,
        'stroke-dasharray': s.dash, 'stroke-linejoin': 'round', 'data-series': s.label, 'data-points': s.points.length,
      }));
      if (s.markers) {
        for (const p of s.points) {
          const c = el('circle', { cx: sx(p[0]).toFixed(1), cy: sy(p[1]).toFixed(1), r: 3.2, fill: s.color, class: 'point' });
          c.appendChild(el('title', {}, `${s.label}: ${fmtPair(spec, panel, p)}`));
          data.appendChild(c);
        }
      }
    }
    g.appendChild(data);

    // event lines
    for (const e of events) {
      const x = sx(e.x);
      g.appendChild(el('line', { x1: x, x2: x, y1: y0, y2: y0 + h, class: 'event', stroke: e.color || '#555' }));
    }

    // x tick labels on the last panel
    if (pi === spec.panels.length - 1) {
      for (const t of xt.ticks) {
        g.appendChild(el('text', { x: sx(t), y: y0 + h + 16, class: 'tick', 'text-anchor': 'middle' }, spec.x.format ? spec.x.format(t) : tickLabel(t, xt.step)));
      }
      g.appendChild(el('text', { x: margin.left + plotW / 2, y: y0 + h + 38, class: 'axis-label', 'text-anchor': 'middle' }, spec.x.label));
    }
    svg.appendChild(g);
    panels.push({ panel, sy, y0, h, yt });
    y0 += h + gap;
  });

  // event labels above the first panel
  events.forEach((e, i) => {
    const x = sx(e.x);
    const { level, anchor } = labels.place[i];
    const y = top - 6 - 14 * level;
    svg.appendChild(el('line', { x1: x, x2: x, y1: y - 9, y2: top, class: 'event', stroke: e.color || '#555' }));
    svg.appendChild(el('text', { x: anchor === 'end' ? x - 3 : x + 3, y, 'text-anchor': anchor, class: 'event-label', fill: e.color || '#333' }, e.label));
  });

  addReadout(svg, spec, panels, sx, xt, margin, plotW, top, height - margin.bottom);
  return svg;
}

function fmtPair(spec, panel, p) {
  return `${spec.x.label.replace(/ \(.*/, '')} ${(spec.x.format || fmt)(p[0])}, ${panel.y.label.replace(/ \(.*/, '')} ${fmt(p[1])}`;
}

function fmt(v) {
  const a = Math.abs(v);
  const d = a >= 1000 ? 0 : a >= 100 ? 1 : 2;
  return v.toLocaleString('en-US', { minimumFractionDigits: d, maximumFractionDigits: d });
}

// Staggers event labels on as many rows as needed so they do not overlap;
// a label that would run past the right edge is written leftwards of its line.
function layoutEventLabels(events, sx, left, right) {
  const place = [];
  const rows = [];
  const order = events.map((_, i) => i).sort((a, b) => events[a].x - events[b].x);
  for (const i of order) {
    const x = sx(events[i].x);
    const w = events[i].label.length * 6.3 + 6;
    const anchor = x + w > right + 24 ? 'end' : 'start';
    const span = anchor === 'end' ? [x - w, x] : [x, x + w];
    let level = 0;
    while (rows[level] && rows[level].some(([a, b]) => span[0] < b + 4 && span[1] > a - 4)) level++;
    (rows[level] = rows[level] || []).push(span);
    place[i] = { level, anchor };
  }
  return { levels: rows.length, place };
}

// A crosshair that follows the pointer and lists each series' value there.
function addReadout(svg, spec, panels, sx, xt, margin, plotW, top, bottom) {
  const cross = el('line', { y1: top, y2: bottom, class: 'crosshair', visibility: 'hidden' });
  const box = el('g', { class: 'readout', visibility: 'hidden' });
  const bg = el('rect', { rx: 4, ry: 4 });
  const text = el('text', {});
  box.appendChild(bg);
  box.appendChild(text);
  svg.appendChild(cross);
  svg.appendChild(box);
  const hit = el('rect', { x: margin.left, y: top, width: plotW, height: bottom - top, fill: 'transparent', class: 'hit' });
  svg.appendChild(hit);
  const toX = (evt) => {
    const pt = svg.createSVGPoint();
    pt.x = evt.clientX;
    pt.y = evt.clientY;
    const m = svg.getScreenCTM();
    return m ? pt.matrixTransform(m.inverse()).x : null;
  };
  hit.addEventListener('pointermove', (evt) => {
    const px = toX(evt);
    if (px === null) return;
    const x = xt.lo + ((px - margin.left) / plotW) * (xt.hi - xt.lo);
    const lines = [`${spec.x.label}: ${fmt(x)}`];
    for (const { panel } of panels)
      for (const s of panel.series) {
        const y = yAt(s.points, x);
        if (y !== null && !s.noReadout) lines.push(`${s.label}: ${fmt(y)} ${panel.y.short || ''}`.trimEnd());
      }
    text.textContent = '';
    lines.forEach((l, i) => text.appendChild(el('tspan', { x: 8, dy: i ? 15 : 16 }, l)));
    const w = Math.max(...lines.map((l) => l.length)) * 6.3 + 16;
    const h = lines.length * 15 + 10;
    bg.setAttribute('width', w);
    bg.setAttribute('height', h);
    const bx = px + w + 12 > margin.left + plotW ? px - w - 10 : px + 10;
    box.setAttribute('transform', `translate(${bx},${top + 4})`);
    cross.setAttribute('x1', px);
    cross.setAttribute('x2', px);
    cross.setAttribute('visibility', 'visible');
    box.setAttribute('visibility', 'visible');
  });
  hit.addEventListener('pointerleave', () => {
    cross.setAttribute('visibility', 'hidden');
    box.setAttribute('visibility', 'hidden');
  });
}
