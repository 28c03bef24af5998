// The takeoff and landing time-history charts. Their distances come in ft and
// are drawn in the length unit chosen; speeds stay in kt.
import { lineChart, endChart } from './chart.js';
import { $ } from './dom.js';
import { kt } from './format.js';
import { lengthUnit, quantityNumber, quantityText } from './units.js';

// A distance in ft as a chart's text, to a tenth of the length unit chosen.
const length = (v) => quantityText('length', v, 1);

// The steps of one segment of the final iteration, as objects, from the
// history's columns (`history_format: "columns"`: one array per variable).
function historyRows(history) {
  const column = (name) => history.series[history.columns.indexOf(name)];
  const [segment, iteration, step, t, d, v, theta, alpha, h] = ['segment', 'iteration', 'integration_step', 'time_s', 'distance_ft',
    'airspeed_kt', 'theta_deg', 'alpha_deg', 'height_ft'].map(column);
  const rows = segment.map((s, i) => ({ segment: s, iteration: iteration[i], step: step[i], t: t[i], d: d[i], v: v[i], theta: theta[i], alpha: alpha[i], h: h[i] }));
  const last = rows.reduce((m, r) => Math.max(m, r.iteration), 0);
  return (segment) => rows.filter((r) => r.segment === segment && r.iteration === last && r.step);
}

// One segment on the common timeline. The rows' time and distance count from
// the segment's origin (negative for a backward integration); `duration` and
// `length` are the summary's, which end the segment exactly where the program
// interpolated its event. `start` and `end` are the known boundary points in
// forward order; the rows between them are shifted to begin at (t0, d0).
function track(rows, { backward, duration, length, t0, d0, start, end }) {
  const inside = rows
    .map((r) => ({ ...r, u: backward ? duration + r.t : r.t, x: backward ? length + r.d : r.d }))
    .filter((r) => r.u > 1e-6 && r.u < duration - 1e-6)
    .sort((a, b) => a.u - b.u);
  const nearest = (which) => (inside.length ? inside[which === 'first' ? 0 : inside.length - 1] : {});
  const pts = [
    { t: t0, d: d0, v: start.v, theta: start.theta ?? nearest('first').theta ?? 0, alpha: start.alpha ?? nearest('first').alpha ?? 0 },
    ...inside.map((r) => ({ t: t0 + r.u, d: d0 + r.x, v: r.v, theta: r.theta, alpha: r.alpha })),
    { t: t0 + duration, d: d0 + length, v: end.v, theta: end.theta ?? nearest('last').theta ?? 0, alpha: end.alpha ?? nearest('last').alpha ?? 0 },
  ];
  return pts;
}

function takeoffTimeline(resp) {
  const r = resp.result;
  const s = r.segments;
  const seg = historyRows(r.history);
  const hw = Math.max(0, resp.conditions?.headwind_kt ?? 0);
  const t1 = s.ground_run_to_v1_s, d1 = s.ground_run_to_v1_ft;
  const t3 = s.v1_to_vr_s, d3 = s.v1_to_vr_ft;
  const run = track(seg(10), { backward: false, duration: t1, length: d1, t0: 0, d0: 0, start: { v: hw }, end: { v: r.v1_kt } });
  const continued = track(seg(6), { backward: true, duration: t3, length: d3, t0: t1, d0: d1, start: { v: r.v1_kt }, end: { v: r.vr_kt, theta: 0 } });
  const rotation = track(seg(4), {
    backward: true, duration: s.rotation_s, length: s.rotation_ft, t0: t1 + t3, d0: d1 + d3,
    start: { v: r.vr_kt, theta: 0 }, end: { v: r.vlof_kt, theta: r.liftoff?.alpha_deg, alpha: r.liftoff?.alpha_deg },
  });
  const aborted = track(seg(8), { backward: false, duration: s.stop_from_v1_s, length: s.stop_from_v1_ft, t0: t1, d0: d1, start: { v: r.v1_kt }, end: { v: hw } });
  return { run, engineOut: [...continued, ...rotation.slice(1)], aborted, t1, tr: t1 + t3, tlof: t1 + t3 + s.rotation_s, tstop: t1 + s.stop_from_v1_s };
}

export function resetPlot(figId, text) {
  const plot = $(figId).querySelector('.plot');
  endChart(plot);
  plot.classList.add('empty');
  plot.textContent = text;
}

export const C = { run: '#1d5fb4', out: '#c05a12', abort: '#b3261e', ink: '#333', grey: '#5b6470', avail: '#1e7b48' };

// The dashed line at a distance available (in ft), when one is given, in the length unit chosen.
export function availableLine(feet, what) {
  const L = lengthUnit();
  return Number.isFinite(feet) ? [{ y: L.of(feet), label: `${what} ${quantityNumber('length', feet, 1).replace(/\.0$/, '')} ${L.name}`, color: C.avail }] : [];
}

// A chart's distance panel: its label and unit in the length unit chosen. `points` map [t, ft] to [t, the unit shown].
export function distancePanel(label) {
  const L = lengthUnit();
  return { y: { label: `${label} (${L.name})`, unit: L.name }, points: (pts) => pts.map(([x, ft]) => [x, L.of(ft)]) };
}

export function renderTakeoffChart(resp, available) {
  const plot = $('takeoff-chart').querySelector('.plot');
  const r = resp.result;
  if (!r.history || !(r.continued_time_s > 0 || r.aborted_time_s > 0))
    return resetPlot('takeoff-chart', `No time history: the takeoff ended with status ${r.status.replaceAll('_', ' ')}.`);
  const tl = takeoffTimeline(resp);
  const P = (pts, key) => pts.map((p) => [p.t, p[key]]);
  const D = distancePanel('Distance');
  lineChart(plot, {
    title: 'Takeoff time history',
    note: atmosphereNote(resp),
    x: { label: 'Time from brake release (s)' },
    legend: [
      { label: 'All engines, 0 to V1', color: C.run },
      { label: 'Engine out, continued takeoff', color: C.out },
      { label: 'Aborted, V1 to stop', color: C.abort },
      { label: 'alpha (dashed)', color: C.grey, dash: '5 3' },
    ],
    events: [
      { x: tl.t1, label: `Engine failure V1 ${kt(r.v1_kt)} kt`, color: C.ink },
      { x: tl.tr, label: `Rotation VR ${kt(r.vr_kt)} kt`, color: C.out },
      { x: tl.tlof, label: `Liftoff VLOF ${kt(r.vlof_kt)} kt`, color: C.out },
      { x: tl.tstop, label: `Stop ${length(r.aborted_distance_ft)}`, color: C.abort },
    ],
    panels: [
      {
        height: 170, y: { label: 'Airspeed (kt)', unit: 'kt', zero: true },
        series: [
          { label: 'All engines', color: C.run, points: P(tl.run, 'v') },
          { label: 'Continued', color: C.out, points: P(tl.engineOut, 'v') },
          { label: 'Aborted', color: C.abort, points: P(tl.aborted, 'v') },
        ],
      },
      {
        height: 170, y: { ...D.y, zero: true },
        series: [
          { label: 'All engines', color: C.run, points: D.points(P(tl.run, 'd')) },
          { label: 'Continued', color: C.out, points: D.points(P(tl.engineOut, 'd')) },
          { label: 'Aborted', color: C.abort, points: D.points(P(tl.aborted, 'd')) },
        ],
        lines: availableLine(available, 'Runway available'),
      },
      {
        height: 130, y: { label: 'Attitude, alpha (deg)', unit: 'deg', zero: true },
        series: [
          { label: 'Attitude', color: C.out, points: P(tl.engineOut, 'theta') },
          { label: 'Alpha', color: C.out, dash: '5 3', points: P(tl.engineOut, 'alpha') },
          { label: 'Alpha, all engines', color: C.run, dash: '5 3', points: P(tl.run, 'alpha'), noReadout: true },
          { label: 'Alpha, aborted', color: C.abort, dash: '5 3', points: P(tl.aborted, 'alpha'), noReadout: true },
        ],
      },
    ],
  });
}

// Which day the run is of: a chart of one atmosphere says so.
export function atmosphereNote(resp) {
  const c = resp.conditions || {};
  const a = c.atmosphere || {};
  const day = a.day === 'temperature' ? `${a.temperature_F} °F` : `${a.day || 'standard'} day`;
  return `${(c.weight_lb ?? 0).toLocaleString('en-US')} lb, runway at ${quantityText('length', c.runway_altitude_ft ?? 0)}, ${day}`;
}

function landingTimeline(resp) {
  const r = resp.result;
  const s = r.segments;
  const seg = historyRows(r.history);
  const hw = Math.max(0, resp.conditions?.headwind_kt ?? 0);
  const td = r.touchdown || {};
  const obstacleHeight = resp.rules?.obstacle_height_ft ?? 50;
  const air = [
    { t: 0, d: 0, v: r.approach_speed_kt, h: obstacleHeight },
    { t: r.air_time_s, d: r.air_distance_ft, v: r.approach_speed_kt, h: 0 },
  ];
  const nose = track(seg(6), {
    backward: false, duration: s.nosedown_time_s, length: s.nosedown_distance_ft, t0: r.air_time_s, d0: r.air_distance_ft,
    start: { v: r.approach_speed_kt, theta: td.theta_deg }, end: { v: s.nosedown_speed_kt, theta: 0 },
  });
  const brake = track(seg(8), {
    backward: false, duration: s.braking_time_s, length: s.braking_distance_ft, t0: r.air_time_s + s.nosedown_time_s,
    d0: r.air_distance_ft + s.nosedown_distance_ft, start: { v: s.nosedown_speed_kt }, end: { v: hw },
  });
  return { air, nose, brake, ttd: r.air_time_s, tnd: r.air_time_s + s.nosedown_time_s, tstop: r.total_time_s };
}

export function renderLandingChart(resp, available) {
  const plot = $('landing-chart').querySelector('.plot');
  const r = resp.result;
  if (!r.history || !(r.total_time_s > 0))
    return resetPlot('landing-chart', `No time history: the landing ended with status ${r.status.replaceAll('_', ' ')}.`);
  const tl = landingTimeline(resp);
  const P = (pts, key) => pts.map((p) => [p.t, p[key]]);
  const D = distancePanel('Distance');
  const ground = [...tl.nose, ...tl.brake.slice(1)];
  lineChart(plot, {
    title: 'Landing time history',
    note: atmosphereNote(resp),
    x: { label: 'Time from the obstacle (s)' },
    legend: [
      { label: 'Air, obstacle to touchdown', color: C.run },
      { label: 'Ground roll, touchdown to stop', color: C.abort },
    ],
    events: [
      { x: tl.ttd, label: `Touchdown ${length(r.air_distance_ft)}`, color: C.ink },
      { x: tl.tnd, label: `Nosedown ${kt(r.segments.nosedown_speed_kt)} kt`, color: C.grey },
      { x: tl.tstop, label: `Stop ${length(r.total_distance_ft)}`, color: C.abort },
    ],
    panels: [
      {
        height: 170, y: { label: 'Airspeed (kt)', unit: 'kt', zero: true },
        series: [
          { label: 'Air', color: C.run, points: P(tl.air, 'v') },
          { label: 'Ground', color: C.abort, points: P(ground, 'v') },
        ],
      },
      {
        height: 170, y: { ...D.y, zero: true },
        series: [
          { label: 'Air', color: C.run, points: D.points(P(tl.air, 'd')) },
          { label: 'Ground', color: C.abort, points: D.points(P(ground, 'd')) },
        ],
        lines: availableLine(available, 'Landing distance available'),
      },
    ],
  });
}
