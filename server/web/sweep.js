// The weight sweep: the weight and altitude charts and their CSV downloads.
// The distances and altitudes come in ft and are drawn in the length unit
// chosen; the CSV is the API's, in ft.
import { lineChart } from './chart.js';
import { $, setText } from './dom.js';
import { fmt, lb } from './format.js';
import { ApiProblem, send, api } from './http.js';
import { showProblem } from './problems.js';
import { PHASES } from './phases.js';
import { STATUS_OK } from './results.js';
import { resetPlot, availableLine, distancePanel, C } from './histories.js';
import { accuracyText } from './analyses.js';
import { lengthUnit, quantityText } from './units.js';

const altitude = (ft) => quantityText('length', ft, 0);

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

// A /v1/charts request for some altitudes of the sweep, of the phases given
// (both, or one when the landing flies another aircraft); the weight limits
// when a distance available is given.
function chartsRequest(base, sweep, altitudes, phases = ['takeoff', 'landing']) {
  const body = {
    aircraft_id: phases.includes('takeoff') ? base.aircraft_id : base.landing_aircraft_id,
    weights_lb: sweep.weights,
    runway_altitudes_ft: altitudes,
    atmospheres: sweep.atmospheres,
    ...Object.fromEntries(phases.map((p) => [PHASES[p].rulesKey, base[PHASES[p].rulesKey]])),
    accuracy: base.accuracy,
  };
  // Every point on the case's runway in its wind; the altitudes and atmospheres are the sweep's own.
  const { headwind_kt, runway, wind } = base.conditions;
  Object.assign(body, headwind_kt !== undefined ? { headwind_kt } : {}, runway ? { runway } : {}, wind ? { wind } : {});
  const limits = base.limits;
  const asked = limits.asked.filter((p) => phases.includes(p));
  for (const phase of asked) if (!limits.declared[phase]) body[PHASES[phase].available] = limits[PHASES[phase].available];
  if (asked.length) Object.assign(body, { min_weight_lb: limits.min_weight_lb, max_weight_lb: limits.max_weight_lb });
  return body;
}

// One altitude's curves. A landing on another aircraft than the takeoff is
// asked apart, and its landing figures joined to the takeoff's points.
async function altitudeCurves(base, sweep, altitude, signal) {
  const ask = (phases) => api('POST', '/v1/charts', chartsRequest(base, sweep, [altitude], phases), 'application/json', signal);
  if (base.landing_aircraft_id === base.aircraft_id) return ask(undefined);
  const [takeoff, landing] = await Promise.all([ask(['takeoff']), ask(['landing'])]);
  const curves = takeoff.curves.map((c, j) => ({
    ...c,
    points: c.points.map((p, k) => ({ ...p, landing: landing.curves[j].points[k].landing })),
    landing_weight_limit: landing.curves[j].landing_weight_limit,
  }));
  return { ...takeoff, curves };
}

let lastCharts = null; // the whole sweep's /v1/charts request, for the CSV downloads
let drawn = null; // what the charts were drawn from: {curves, sweep, base, accuracy, limits}, for a change of units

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
  drawn = null;
  enableCsv(false, false);
  progress(0, total, `0 of ${total} altitudes`);
  $('altitude-chart').dataset.state = limits ? 'running' : 'skipped';
  if (!limits) {
    resetPlot('altitude-chart', 'Give a runway length or landing distance available to chart the field-limited weight.');
    setText('altitude-note', '');
  }
  let answer;
  for (let i = 0; i < total; i++) {
    answer = await altitudeCurves(base, sweep, sweep.altitudes[i], signal);
    answer.curves.forEach((c, j) => curves.push({ ...c, altIndex: i, atmIndex: j }));
    progress(i + 1, total, `${i + 1} of ${total} altitudes`);
    drawn = { curves, sweep, base, accuracy: answer.accuracy, limits };
    redrawSweep();
  }
  // The CSV is of one aircraft: a case that lands another one has none.
  const oneAircraft = base.landing_aircraft_id === base.aircraft_id;
  lastCharts = oneAircraft ? chartsRequest(base, sweep, sweep.altitudes) : null;
  enableCsv(oneAircraft, oneAircraft && limits);
  $('weight-chart').dataset.state = 'done';
  if (limits) $('altitude-chart').dataset.state = 'done';
}

// The charts no longer show the sweep (it failed, or was not run): a change of units draws nothing.
export function forgetSweep() {
  drawn = null;
}

// Draws the sweep's charts again from the answers already on the page (after a change of units): no request.
export function redrawSweep() {
  if (!drawn) return;
  const { curves, sweep, base, accuracy, limits } = drawn;
  drawWeightChart(curves, sweep, base, accuracy);
  if (limits) drawAltitudeChart(curves, sweep, base, accuracy);
}

function chartLegend(curves, sweep) {
  const alts = [...new Set(curves.map((c) => c.altIndex))];
  const legend = alts.map((i) => ({ label: `Runway at ${altitude(sweep.altitudes[i])}`, color: pick(ALT_COLORS, i), marker: true }));
  if (sweep.atmospheres.length > 1)
    sweep.atmospheres.forEach((a, j) => legend.push({ label: atmName(a), color: C.grey, dash: pick(DASHES, j) }));
  return legend;
}

function drawChart(figId, spec) {
  lineChart($(figId).querySelector('.plot'), spec);
}

// What the sweep holds besides the weights: the atmospheres, named, and the wind.
function sweepNote(sweep, base) {
  const { headwind_kt, wind } = base.conditions;
  const said = wind ? `, wind from ${fmt(wind.from_deg, 0)}° at ${fmt(wind.speed_kt, 0)} kt` : headwind_kt ? `, headwind ${fmt(headwind_kt, 0)} kt` : '';
  return `${sweep.atmospheres.map(atmName).join(', ')}${said}`;
}

function drawWeightChart(curves, sweep, base, accuracy) {
  const weight = base.conditions.weight_lb;
  const L = base.limits;
  const several = sweep.atmospheres.length > 1;
  const skipped = [];
  const of = lengthUnit().of;
  const series = (phase, key) =>
    curves.map((c) => {
      const name = several ? `${altitude(c.runway_altitude_ft)}, ${atmName(c.atmosphere)}` : altitude(c.runway_altitude_ft);
      const pts = [];
      for (const p of c.points) {
        const res = p[phase];
        if (res && STATUS_OK.has(res.status) && Number.isFinite(res[key])) pts.push([p.weight_lb, of(res[key])]);
        else if (res) skipped.push(`${phase} ${lb(p.weight_lb)} lb at ${name}: ${res.status}`);
      }
      return { label: name, color: pick(ALT_COLORS, c.altIndex), dash: pick(DASHES, c.atmIndex), points: pts, markers: true };
    });
  const lo = Math.min(...sweep.weights), hi = Math.max(...sweep.weights);
  const events = Number.isFinite(weight) && weight >= lo && weight <= hi ? [{ x: weight, label: `This case ${lb(weight)} lb`, color: C.ink }] : [];
  drawChart('weight-chart', {
    title: 'Field lengths against weight',
    note: sweepNote(sweep, base),
    x: { label: 'Gross weight (lb)', format: lb },
    legend: chartLegend(curves, sweep),
    events,
    panels: [
      { height: 190, y: distancePanel('Balanced field').y, series: series('takeoff', 'balanced_field_length_ft'),
        lines: L.asked.includes('takeoff') ? availableLine(L.runway_length_available_ft, L.declared.takeoff ? 'TORA' : 'Runway available') : [] },
      { height: 190, y: distancePanel('Landing total').y, series: series('landing', 'total_distance_ft'),
        lines: L.asked.includes('landing') ? availableLine(L.landing_distance_available_ft, L.declared.landing ? 'LDA' : 'Landing distance available') : [] },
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
  const unit = lengthUnit();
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
        const where = `${phase} at ${altitude(c.runway_altitude_ft)}, ${atmName(c.atmosphere)}`;
        if (w.weight_lb != null) pts.push([unit.of(c.runway_altitude_ft), w.weight_lb]);
        else notes.none[1].push(where);
        if (w.status === 'max_weight_fits') notes.all[1].push(where);
        if (w.distance_jumps) notes.jump[1].push(where);
        if (w.status === 'deadline_exceeded') notes.late[1].push(where);
      }
      pts.sort((p, q) => p[0] - q[0]);
      return { label: atmName(a), color: pick(ALT_COLORS, j), points: pts, markers: true, decimals: 0 };
    });
    const own = base.conditions.weight_lb;
    const lines = Number.isFinite(own) ? [{ y: own, label: `This case ${lb(own)} lb`, color: C.ink }] : [];
    return { height: 190, y: { label: `${P.title} weight limit (lb)`, unit: 'lb' }, series, lines };
  });
  const h = base.conditions.field ? NaN : base.conditions.runway_altitude_ft ?? 0; // a field elevation's pressure altitude is the answer's
  const alts = curves.map((c) => c.runway_altitude_ft);
  const events = h >= Math.min(...alts) && h <= Math.max(...alts) ? [{ x: unit.of(h), label: `This case ${altitude(h)}`, color: C.ink }] : [];
  drawChart('altitude-chart', {
    title: 'Field-limited weight against runway altitude',
    note: sweepNote(sweep, base),
    x: { label: `Runway altitude (${unit.name})`, format: (v) => fmt(v, 0) },
    legend: sweep.atmospheres.map((a, j) => ({ label: atmName(a), color: pick(ALT_COLORS, j), marker: true })),
    events,
    panels,
  });
  setText('altitude-caption', base.limits.asked.map((phase) => `${L.declared[phase] ? PHASES[phase].declaredName : PHASES[phase].availableName} ${quantityText('length', L[PHASES[phase].available], 0)}`).join(', ') +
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
