// The weight sweep: the weight and altitude charts and their CSV downloads.
import { lineChart } from './chart.js';
import { $, setText } from './dom.js';
import { fmt, lb } from './format.js';
import { ApiProblem, send, api } from './http.js';
import { showProblem } from './problems.js';
import { PHASES } from './phases.js';
import { STATUS_OK } from './results.js';
import { resetPlot, C } from './histories.js';
import { accuracyText } from './analyses.js';

const ALT_COLORS = ['#1d5fb4', '#d4691c', '#2e7d4f', '#7b4fb3', '#b3261e', '#0f8a8a', '#8a6d0f', '#555'];
const DASHES = [undefined, '7 4', '2 3', '10 3 2 3', '4 2', '1 3'];
const pick = (list, i) => list[i % list.length];

function atmName(a) {
  return a.day === 'temperature' ? `${fmt(a.temperature_F, 0)} °F` : `${a.day} day`;
}

export function progress(done, total, text) {
  const box = $('sweep-progress');
  const bar = box.querySelector('progress');
  bar.hidden = total === 0;
  bar.max = Math.max(1, total);
  bar.value = done;
  box.querySelector('.label').textContent = text;
  box.dataset.done = String(done);
  box.dataset.total = String(total);
}

// A /v1/charts request for some altitudes of the sweep; the weight limits when a distance available is given.
function chartsRequest(base, sweep, altitudes) {
  const body = {
    aircraft_id: base.aircraft_id,
    weights_lb: sweep.weights,
    runway_altitudes_ft: altitudes,
    atmospheres: sweep.atmospheres,
    takeoff_rules: base.takeoff_rules,
    landing_rules: base.landing_rules,
    accuracy: base.accuracy,
  };
  if (base.conditions.headwind_kt !== undefined) body.headwind_kt = base.conditions.headwind_kt;
  const limits = base.limits;
  for (const phase of limits.asked) body[PHASES[phase].available] = limits[PHASES[phase].available];
  if (limits.asked.length) Object.assign(body, { min_weight_lb: limits.min_weight_lb, max_weight_lb: limits.max_weight_lb });
  return body;
}

let lastCharts = null; // the whole sweep's /v1/charts request, for the CSV downloads

export function enableCsv(weights, limits) {
  $('weight-csv').disabled = !weights;
  $('altitude-csv').disabled = !limits;
}

// One /v1/charts request per altitude (the server solves each curve once and
// keeps it, so the CSV of the whole sweep afterwards costs no solving).
export async function runSweep(base, sweep, signal) {
  const curves = [];
  const total = sweep.altitudes.length;
  const limits = base.limits.asked.length > 0;
  lastCharts = null;
  enableCsv(false, false);
  progress(0, total, `0 of ${total} altitudes`);
  $('altitude-chart').dataset.state = limits ? 'running' : 'skipped';
  if (!limits) {
    resetPlot('altitude-chart', 'Give a runway length or landing distance available to chart the field-limited weight.');
    setText('altitude-note', '');
  }
  let answer;
  for (let i = 0; i < total; i++) {
    answer = await api('POST', '/v1/charts', chartsRequest(base, sweep, [sweep.altitudes[i]]), 'application/json', signal);
    answer.curves.forEach((c, j) => curves.push({ ...c, altIndex: i, atmIndex: j }));
    progress(i + 1, total, `${i + 1} of ${total} altitudes`);
    drawWeightChart(curves, sweep, base.conditions.weight_lb, answer.accuracy);
    if (limits) drawAltitudeChart(curves, sweep, base, answer.accuracy);
  }
  lastCharts = chartsRequest(base, sweep, sweep.altitudes);
  enableCsv(true, limits);
  $('weight-chart').dataset.state = 'done';
  if (limits) $('altitude-chart').dataset.state = 'done';
}

function chartLegend(curves, sweep) {
  const alts = [...new Set(curves.map((c) => c.altIndex))];
  const legend = alts.map((i) => ({ label: `Runway at ${fmt(sweep.altitudes[i], 0)} ft`, color: pick(ALT_COLORS, i), marker: true }));
  if (sweep.atmospheres.length > 1)
    sweep.atmospheres.forEach((a, j) => legend.push({ label: atmName(a), color: C.grey, dash: pick(DASHES, j) }));
  return legend;
}

function drawChart(figId, spec) {
  const plot = $(figId).querySelector('.plot');
  plot.classList.remove('empty');
  plot.replaceChildren(lineChart({ width: 820, ...spec }));
}

function drawWeightChart(curves, sweep, weight, accuracy) {
  const several = sweep.atmospheres.length > 1;
  const skipped = [];
  const series = (phase, key) =>
    curves.map((c) => {
      const name = several ? `${fmt(c.runway_altitude_ft, 0)} ft, ${atmName(c.atmosphere)}` : `${fmt(c.runway_altitude_ft, 0)} ft`;
      const pts = [];
      for (const p of c.points) {
        const res = p[phase];
        if (res && STATUS_OK.has(res.status) && Number.isFinite(res[key])) pts.push([p.weight_lb, res[key]]);
        else if (res) skipped.push(`${phase} ${lb(p.weight_lb)} lb at ${name}: ${res.status}`);
      }
      return { label: name, color: pick(ALT_COLORS, c.altIndex), dash: pick(DASHES, c.atmIndex), points: pts, markers: true };
    });
  const lo = Math.min(...sweep.weights), hi = Math.max(...sweep.weights);
  const events = Number.isFinite(weight) && weight >= lo && weight <= hi ? [{ x: weight, label: `This case ${lb(weight)} lb`, color: C.ink }] : [];
  drawChart('weight-chart', {
    title: 'Balanced field length and landing distance against weight',
    x: { label: 'Gross weight (lb)', format: lb },
    legend: chartLegend(curves, sweep),
    events,
    panels: [
      { height: 190, y: { label: 'Balanced field (ft)', short: 'ft' }, series: series('takeoff', 'balanced_field_length_ft') },
      { height: 190, y: { label: 'Landing total (ft)', short: 'ft' }, series: series('landing', 'total_distance_ft') },
    ],
  });
  setText('sweep-note', (skipped.length
    ? `Not plotted (no converged answer): ${skipped.join('; ')}.`
    : 'Balanced field length (larger of continued and aborted) and total landing distance over the obstacle; every case converged.') +
    ` Accuracy: ${accuracyText(accuracy)}.`);
}

// The field-limited weight of each curve against its altitude: one panel per phase asked, one line per atmosphere.
function drawAltitudeChart(curves, sweep, base, accuracy) {
  const L = base.limits;
  const notes = {
    none: ['No weight in the range fits (not plotted)', []],
    all: [`The whole range fits (the limit lies above ${lb(L.max_weight_lb)} lb)`, []],
    jump: ['The distance jumps at the limit (no weight puts it within a foot)', []],
    late: ['The compute deadline cut the search', []],
  };
  const panels = base.limits.asked.map((phase) => {
    const P = PHASES[phase];
    const series = sweep.atmospheres.map((a, j) => {
      const pts = [];
      for (const c of curves.filter((c) => c.atmIndex === j)) {
        const w = c[`${phase}_weight_limit`];
        if (!w) continue;
        const where = `${phase} at ${fmt(c.runway_altitude_ft, 0)} ft, ${atmName(c.atmosphere)}`;
        if (w.weight_lb != null) pts.push([c.runway_altitude_ft, w.weight_lb]);
        else notes.none[1].push(where);
        if (w.status === 'max_weight_fits') notes.all[1].push(where);
        if (w.distance_jumps) notes.jump[1].push(where);
        if (w.status === 'deadline_exceeded') notes.late[1].push(where);
      }
      pts.sort((p, q) => p[0] - q[0]);
      return { label: `${P.title}, ${atmName(a)}`, color: pick(ALT_COLORS, j), points: pts, markers: true };
    });
    return { height: 190, y: { label: `${P.title} weight limit (lb)`, short: 'lb' }, series };
  });
  const h = base.conditions.runway_altitude_ft ?? 0;
  const alts = curves.map((c) => c.runway_altitude_ft);
  const events = h >= Math.min(...alts) && h <= Math.max(...alts) ? [{ x: h, label: `This case ${fmt(h, 0)} ft`, color: C.ink }] : [];
  drawChart('altitude-chart', {
    title: 'Field-limited weight against runway altitude',
    x: { label: 'Runway altitude (ft)', format: (v) => fmt(v, 0) },
    legend: sweep.atmospheres.map((a, j) => ({ label: atmName(a), color: pick(ALT_COLORS, j), marker: true })),
    events,
    panels,
  });
  setText('altitude-caption', base.limits.asked.map((phase) => `${PHASES[phase].availableName} ${lb(L[PHASES[phase].available])} ft`).join(', ') +
    `; weights searched ${lb(L.min_weight_lb)} to ${lb(L.max_weight_lb)} lb`);
  const said = Object.values(notes).filter(([, places]) => places.length).map(([what, places]) => `${what}: ${places.join('; ')}.`);
  setText('altitude-note', [...said, `Accuracy: ${accuracyText(accuracy)}.`].join(' '));
}

export async function downloadCsv(table) {
  if (!lastCharts) return;
  const query = table === 'weight-limits' ? '?format=csv&table=weight-limits' : '?format=csv';
  try {
    const { text, type } = await send('POST', `/v1/charts${query}`, lastCharts, { accept: 'text/csv' });
    const url = URL.createObjectURL(new Blob([text], { type: type || 'text/csv' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = table === 'weight-limits' ? 'milstol-weight-limits.csv' : 'milstol-chart.csv';
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    showProblem('charts-csv', e.problem);
  }
}
