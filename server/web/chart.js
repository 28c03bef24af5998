// Line charts on uPlot (server/web/vendor/uPlot.esm.js, 1.6.32): stacked panels sharing one x
// axis, with a labelled readout that follows the pointer or the arrow keys,
// drag and button zoom, lines at the distances available, event marks, and
// the same numbers as a table for keyboard and screen-reader users.
import uPlot from './uPlot.js'; // server/web/vendor/, served by its name

const FONT_FAMILY = 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif';
const TEXT_PX = 12; // canvas text is drawn at CSS pixels: it does not shrink with the chart
const MUTED = '#3e4852';
const live = new WeakMap(); // plot element -> ends the chart drawn in it

export function fmtValue(v, decimals) {
  if (!Number.isFinite(v)) return '—';
  const a = Math.abs(v);
  const d = decimals ?? (a >= 1000 ? 0 : a >= 100 ? 1 : 2);
  return v.toLocaleString('en-US', { minimumFractionDigits: d, maximumFractionDigits: d });
}

// Linear interpolation of y at x on points sorted by x; null outside them.
function yAt(points, x) {
  if (!points.length || x < points[0][0] || x > points[points.length - 1][0]) return null;
  let lo = 0, hi = points.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (points[mid][0] <= x) lo = mid;
    else hi = mid;
  }
  const [x0, y0] = points[lo], [x1, y1] = points[hi];
  return x1 === x0 ? y1 : y0 + ((y1 - y0) * (x - x0)) / (x1 - x0);
}

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

// Every x of every series, sorted and unique, and each series' y on them (null where it has none).
function align(panels) {
  const xs = [...new Set(panels.flatMap((p) => p.series.flatMap((s) => s.points.map((pt) => pt[0]))))].sort((a, b) => a - b);
  const index = new Map(xs.map((x, i) => [x, i]));
  const columns = (p) => p.series.map((s) => {
    const ys = new Array(xs.length).fill(null);
    for (const [x, y] of s.points) ys[index.get(x)] = y;
    return ys;
  });
  return { xs, columns };
}

function yRange(panel) {
  const ys = [...panel.series.flatMap((s) => s.points.map((p) => p[1])), ...(panel.lines || []).map((l) => l.y)].filter(Number.isFinite);
  let lo = Math.min(...ys), hi = Math.max(...ys);
  if (!ys.length) [lo, hi] = [0, 1];
  if (panel.y.zero) lo = Math.min(0, lo);
  const pad = (hi - lo || Math.abs(hi) || 1) * 0.06;
  return [panel.y.zero && lo >= 0 ? 0 : lo - pad, hi + pad];
}

// Dashed lines across the plot at the distances available, with their labels.
function drawLines(u, lines) {
  const { ctx } = u;
  const r = uPlot.pxRatio;
  ctx.save();
  ctx.font = `600 ${Math.round(TEXT_PX * r)}px ${FONT_FAMILY}`;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'bottom';
  for (const line of lines) {
    const y = Math.round(u.valToPos(line.y, 'y', true));
    if (y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
    ctx.strokeStyle = line.color;
    ctx.fillStyle = line.color;
    ctx.lineWidth = 2 * r;
    ctx.setLineDash([8 * r, 4 * r]);
    ctx.beginPath();
    ctx.moveTo(u.bbox.left, y);
    ctx.lineTo(u.bbox.left + u.bbox.width, y);
    ctx.stroke();
    ctx.fillText(line.label, u.bbox.left + u.bbox.width - 4 * r, y - 3 * r);
  }
  ctx.restore();
}

// Vertical marks at the events; their labels on the top panel, staggered so they do not overlap.
function drawEvents(u, events, labelled) {
  const { ctx } = u;
  const r = uPlot.pxRatio;
  ctx.save();
  ctx.font = `600 ${Math.round(TEXT_PX * r)}px ${FONT_FAMILY}`;
  ctx.textBaseline = 'top';
  const rows = [];
  for (const e of [...events].sort((a, b) => a.x - b.x)) {
    const x = Math.round(u.valToPos(e.x, 'x', true));
    if (x < u.bbox.left - 1 || x > u.bbox.left + u.bbox.width + 1) continue;
    ctx.strokeStyle = e.color;
    ctx.lineWidth = r;
    ctx.setLineDash([3 * r, 3 * r]);
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    if (!labelled) continue;
    const w = ctx.measureText(e.label).width + 6 * r;
    const right = x + w > u.bbox.left + u.bbox.width;
    const span = right ? [x - w, x] : [x, x + w];
    let level = 0;
    while (rows[level]?.some(([a, b]) => span[0] < b && span[1] > a)) level++;
    (rows[level] ||= []).push(span);
    ctx.fillStyle = e.color;
    ctx.textAlign = right ? 'right' : 'left';
    ctx.fillText(e.label, right ? x - 3 * r : x + 3 * r, u.bbox.top + (2 + level * (TEXT_PX + 3)) * r);
  }
  ctx.restore();
}

function legendOf(spec) {
  const box = el('ul', 'chart-legend');
  const seen = new Set();
  const items = [...spec.legend || [], ...spec.panels.flatMap((p) => (p.lines || []).map((l) => ({ label: l.label, color: l.color, dash: '8 4' })))];
  for (const item of items) {
    if (seen.has(item.label)) continue;
    seen.add(item.label);
    const li = el('li');
    const swatch = el('span', 'swatch');
    swatch.style.borderTopColor = item.color;
    swatch.style.borderTopStyle = item.dash ? 'dashed' : 'solid';
    if (item.marker) swatch.classList.add('marker');
    li.append(swatch, item.label);
    box.append(li);
  }
  return box;
}

const dashOf = (d) => (typeof d === 'string' ? d.split(/\s+/).map(Number) : d);
const panelName = (panel) => panel.y.label.replace(/ \(.*\)$/, '');
const xName = (spec) => spec.x.label.replace(/ \(.*\)$/, '');

// The numbers of every series as a table, one row per x.
function dataTable(spec, xs) {
  const more = el('details', 'chart-table');
  more.append(el('summary', '', 'Data table'));
  more.addEventListener('toggle', () => {
    if (!more.open || more.querySelector('table')) return;
    const table = el('table', 'grid-table');
    table.createCaption().textContent = `${spec.title}${spec.note ? `, ${spec.note}` : ''}`;
    const head = table.createTHead().insertRow();
    const cols = spec.panels.flatMap((p) => p.series.filter((s) => !s.noTable).map((s) => ({ s, name: `${panelName(p)}, ${s.label}${p.y.unit ? ` (${p.y.unit})` : ''}` })));
    for (const name of [spec.x.label, ...cols.map((c) => c.name)]) {
      const th = el('th', '', name);
      th.scope = 'col';
      head.append(th);
    }
    const body = table.createTBody();
    for (const x of xs) {
      const tr = body.insertRow();
      const th = el('th', '', (spec.x.format || fmtValue)(x));
      th.scope = 'row';
      tr.append(th);
      for (const { s } of cols) {
        const p = s.points.find((pt) => pt[0] === x);
        tr.insertCell().textContent = p ? fmtValue(p[1], s.decimals) : '';
      }
    }
    const scroll = el('div', 'table-scroll');
    scroll.tabIndex = 0;
    scroll.setAttribute('role', 'region');
    scroll.setAttribute('aria-label', `${spec.title}: data table`);
    scroll.append(table);
    more.append(scroll);
  });
  return more;
}

// The readout at x: every series of every panel, named by its panel and its own label.
function readoutLines(spec, x) {
  const lines = [];
  for (const panel of spec.panels)
    for (const s of panel.series) {
      if (s.noReadout) continue;
      const y = yAt(s.points, x);
      if (y !== null) lines.push(`${panelName(panel)}, ${s.label}: ${fmtValue(y, s.decimals)}${panel.y.unit ? ` ${panel.y.unit}` : ''}`);
    }
  return lines;
}

/**
 * Draws into `plot` (an element; its content is replaced):
 * spec = {
 *   title, note,
 *   x: {label, format},
 *   panels: [{height, y: {label, unit, zero}, series: [{label, color, dash, points, markers, noReadout, decimals}], lines: [{y, label, color}]}],
 *   events: [{x, label, color}],
 *   legend: [{label, color, dash, marker}],
 * }
 */
export function lineChart(plot, spec) {
  plot.classList.remove('empty');
  const wrap = el('div', 'chart');
  const tools = el('div', 'chart-tools');
  const readout = el('div', 'chart-readout');
  readout.dataset.testid = 'chart-readout';
  readout.setAttribute('aria-live', 'polite');
  const stack = el('div', 'chart-stack');
  stack.tabIndex = 0;
  stack.setAttribute('role', 'group');
  stack.setAttribute('aria-label', `${spec.title}${spec.note ? `, ${spec.note}` : ''}. Left and right arrows read the values; the data table below lists them all.`);
  const events = spec.events || [];
  const eventList = el('p', 'chart-events');
  eventList.textContent = events.length ? `Marked: ${events.map((e) => e.label).join('; ')}.` : '';
  wrap.append(legendOf(spec), tools, stack, readout);
  live.get(plot)?.();
  plot.replaceChildren(wrap, eventList);
  const { xs, columns } = align(spec.panels);
  plot.append(dataTable(spec, xs));
  if (!xs.length) {
    stack.textContent = 'No points to draw.';
    return;
  }
  const full = [xs[0], xs[xs.length - 1]];
  for (const e of events) {
    full[0] = Math.min(full[0], e.x);
    full[1] = Math.max(full[1], e.x);
  }
  const key = `chart-${Math.random().toString(36).slice(2)}`;
  const plots = [];
  let syncing = false;
  const setX = (min, max) => {
    syncing = true;
    for (const u of plots) u.setScale('x', { min, max });
    syncing = false;
    showRange();
  };
  // The x range shown, on the element (for tests and for whoever reads the page's state).
  const showRange = () => Object.assign(stack.dataset, { xMin: plots[0].scales.x.min, xMax: plots[0].scales.x.max });
  const showReadout = (x) => {
    const lines = x === null ? [] : readoutLines(spec, x);
    readout.replaceChildren(...(x === null ? [] : [el('strong', '', `${xName(spec)} ${(spec.x.format || fmtValue)(x)}`)]), ...lines.map((l) => el('span', '', l)));
  };
  const width = () => Math.max(240, Math.floor(stack.clientWidth || plot.clientWidth || 600));
  spec.panels.forEach((panel, i) => {
    const last = i === spec.panels.length - 1;
    const font = `${TEXT_PX}px ${FONT_FAMILY}`;
    const opts = {
      width: width(),
      height: panel.height || 170,
      legend: { show: false },
      scales: { x: { time: false, range: (u, min, max) => (min === null ? full : [min, max]) }, y: { range: () => yRange(panel) } },
      cursor: { sync: { key }, drag: { x: true, y: false }, points: { size: 7 } },
      axes: [
        { stroke: MUTED, font, labelFont: `600 ${font}`, label: last ? spec.x.label : undefined, size: last ? 44 : 26, labelSize: 18, space: 70,
          values: (u, splits) => splits.map((v) => (last ? (spec.x.format || ((t) => fmtValue(t)))(v) : '')), grid: { stroke: '#e9edf1' }, ticks: { stroke: '#c3cad4' } },
        { stroke: MUTED, font, labelFont: `600 ${font}`, label: panel.y.label, size: 62, labelSize: 20,
          values: (u, splits) => splits.map((v) => fmtValue(v, Math.abs(splits[1] - splits[0]) < 1 ? 1 : 0)), grid: { stroke: '#e9edf1' }, ticks: { stroke: '#c3cad4' } },
      ],
      series: [{ label: spec.x.label }, ...panel.series.map((s) => ({
        label: s.label, stroke: s.color, width: s.width || 2, dash: dashOf(s.dash), spanGaps: true,
        points: { show: Boolean(s.markers), size: 6, fill: s.color, stroke: '#fff' },
      }))],
      hooks: {
        draw: [(u) => {
          drawLines(u, panel.lines || []);
          drawEvents(u, events, i === 0);
        }],
        setCursor: [(u) => {
          if (u.cursor.left == null || u.cursor.left < 0) return;
          showReadout(u.posToVal(u.cursor.left, 'x'));
        }],
        setScale: [(u, scale) => {
          if (scale !== 'x' || syncing || plots.length < spec.panels.length) return;
          setX(u.scales.x.min, u.scales.x.max);
        }],
      },
    };
    const u = new uPlot(opts, [xs, ...columns(panel)], stack);
    u.root.dataset.panel = panelName(panel);
    u.root.dataset.yLabel = panel.y.label; // the axis label drawn on the canvas, for whoever reads the page
    plots.push(u);
  });
  showRange();
  wrap.addEventListener('mouseleave', () => showReadout(null));

  // Zoom by buttons as well as by dragging; the arrow keys walk the readout along x.
  const zoom = (factor) => {
    const { min, max } = plots[0].scales.x;
    const mid = (min + max) / 2;
    const half = Math.min((max - min) * factor, full[1] - full[0]) / 2;
    const lo = Math.max(full[0], Math.min(mid - half, full[1] - 2 * half));
    setX(lo, lo + 2 * half);
  };
  const button = (text, label, onClick) => {
    const b = el('button', 'chart-button', text);
    b.type = 'button';
    b.setAttribute('aria-label', label);
    b.addEventListener('click', onClick);
    tools.append(b);
  };
  button('Zoom in', `${spec.title}: zoom in`, () => zoom(0.5));
  button('Zoom out', `${spec.title}: zoom out`, () => zoom(2));
  button('Reset zoom', `${spec.title}: reset zoom`, () => setX(full[0], full[1]));
  let at = -1;
  stack.addEventListener('keydown', (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1, PageDown: 10, PageUp: -10, Home: -xs.length, End: xs.length }[e.key];
    if (!step) return;
    e.preventDefault();
    at = Math.max(0, Math.min(xs.length - 1, (at < 0 ? 0 : at) + step));
    for (const u of plots) u.setCursor({ left: u.valToPos(xs[at], 'x'), top: u.bbox.height / uPlot.pxRatio / 2 });
    showReadout(xs[at]);
  });
  const resize = new ResizeObserver(() => {
    const w = width();
    for (const u of plots) if (Math.abs(u.width - w) > 2) u.setSize({ width: w, height: u.height });
  });
  resize.observe(stack);
  live.set(plot, () => {
    resize.disconnect();
    for (const u of plots) u.destroy();
  });
}

// Ends the chart drawn in `plot` (its observers and canvases), if any.
export function endChart(plot) {
  live.get(plot)?.();
  live.delete(plot);
}
