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

// The server's TOLD card is for a runway that declares TORA, under the military rules (far-25 has its own figures).
export const toldAsked = (base) => base.limits.declared.takeoff && base.takeoff_rules.standard !== 'far-25';

// The card of the case; its landing when the landing flies the takeoff's aircraft (else the page's own landing stands).
export function toldRequest(base) {
  const body = { aircraft_id: base.aircraft_id, conditions: base.conditions, takeoff_rules: base.takeoff_rules, accuracy: base.accuracy };
  if (base.landing_aircraft_id === base.aircraft_id) body.landing_rules = base.landing_rules;
  return body;
}

// The heaviest weight whose card has an S1, in the weight range of the weight limits.
export function toldWeightLimitRequest(base) {
  const L = base.limits;
  const body = { aircraft_id: base.aircraft_id, conditions: siteOf(base.conditions), takeoff_rules: base.takeoff_rules, accuracy: base.accuracy,
    min_weight_lb: L.min_weight_lb, max_weight_lb: L.max_weight_lb };
  if (L.min_climb_rate_fpm !== undefined) body.min_climb_rate_fpm = L.min_climb_rate_fpm;
  return body;
}

// The card and its weight limit, when the case asks for them: {told, toldLimit} (each undefined when not).
export async function solveTold(base, signal) {
  if (!toldAsked(base)) return {};
  const ask = (path, body) => api('POST', path, body, 'application/json', signal);
  const [told, toldLimit] = await Promise.all([ask('/v1/told', toldRequest(base)), ask('/v1/told/weight-limit', toldWeightLimitRequest(base))]);
  return { told, toldLimit };
}

// The takeoff, landing, weight limits and TOLD card of a case, for its summary (no histories, no sweep).
export async function solveSummary(base, signal) {
  const ask = (path, body) => api('POST', path, body, 'application/json', signal);
  const [takeoff, landing, told, ...limits] = await Promise.all([
    ...PHASE_LIST.map((p) => ask(`/v1/${p}`, phaseRequest(base, p))),
    solveTold(base, signal),
    ...base.limits.asked.map((p) => ask(`/v1/${p}/weight-limit`, weightLimitRequest(base, p))),
  ]);
  return { base, takeoff, landing, ...told, limits: Object.fromEntries(base.limits.asked.map((p, i) => [p, limits[i]])) };
}
