// The request bodies of a case, and solving a case's summary on its own (the case pinned for comparison).
import { api } from './http.js';
import { PHASES, PHASE_LIST } from './phases.js';

// Only the history the charts draw: a step at least this long after the last one kept (the chart is some 800 px
// over 30 to 40 s, so a quarter second is a few pixels); each segment's ends come exactly from the summary. As
// columns (one array per variable, what a chart takes) to six significant digits (a part in a million of a
// chart's span is far below its pixel), which cuts the answer by some 40 %.
export const HISTORY = { history: 'all', history_interval_s: 0.25, history_format: 'columns', history_digits: 6 };

export function phaseRequest(base, phase, extra = {}) {
  const aircraft_id = phase === 'landing' ? base.landing_aircraft_id : base.aircraft_id;
  return { aircraft_id, conditions: base.conditions, rules: base[PHASES[phase].rulesKey], ...extra, accuracy: base.accuracy };
}

const siteOf = ({ weight_lb, ...site }) => site; // the conditions without the weight, which a weight limit finds

// On a runway that declares the phase's distance (TORA, LDA), that is the limit, and the request gives none of its own.
export function weightLimitRequest(base, phase) {
  const P = PHASES[phase];
  const L = base.limits;
  const body = { ...phaseRequest(base, phase), conditions: siteOf(base.conditions), min_weight_lb: L.min_weight_lb, max_weight_lb: L.max_weight_lb };
  if (!L.declared[phase]) body[P.available] = L[P.available];
  if (phase === 'takeoff' && L.min_climb_rate_fpm !== undefined) body.min_climb_rate_fpm = L.min_climb_rate_fpm;
  return body;
}

// The takeoff, landing and weight limits of a case, for its summary (no histories, no sweep).
export async function solveSummary(base, signal) {
  const ask = (path, body) => api('POST', path, body, 'application/json', signal);
  const [takeoff, landing, ...limits] = await Promise.all([
    ...PHASE_LIST.map((p) => ask(`/v1/${p}`, phaseRequest(base, p))),
    ...base.limits.asked.map((p) => ask(`/v1/${p}/weight-limit`, weightLimitRequest(base, p))),
  ]);
  return { base, takeoff, landing, limits: Object.fromEntries(base.limits.asked.map((p, i) => [p, limits[i]])) };
}
