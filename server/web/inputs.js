// Reading a case into request bodies; a bad input throws an InputError.
// The values come from a source: the form itself, or a scenario's saved
// values (a link, or the case pinned for comparison), each in the API's units.
import { $ } from './dom.js';
import { LIMITS, ATMOSPHERES, RULES } from './fields.js';
import { ruleProblem } from './checks.js';
import { PHASES, PHASE_LIST } from './phases.js';
import { apiText, shownRule, fromOtherUnit } from './units.js';
import { readSite } from './site.js';

export class InputError extends Error {
  constructor(inputId, message) {
    super(message);
    this.inputId = inputId;
  }
}

// The form as a source: each control's value in the API's unit, whether the
// browser could not read it as a number, and its text and rule in the unit shown (for the words).
export const formSource = {
  value: (id) => apiText(id),
  unreadable: (id) => Boolean($(id)?.validity?.badInput),
  shown: (id) => [$(id)?.value ?? '', shownRule(id, RULES[id])],
};

// Saved values ({input id: text}) as a source.
export function valuesSource(values) {
  return { value: (id) => values[id] ?? '', unreadable: () => false, shown: (id) => [values[id] ?? '', RULES[id]] };
}

// What is wrong with one field's text, in words ('' when nothing is).
export function fieldProblem(src, id, { required = false } = {}) {
  if (src.unreadable(id)) return 'is not a number';
  const text = String(src.value(id)).trim();
  const rule = RULES[id];
  if (rule?.onlyWith && src.value(rule.onlyWith.id) !== rule.onlyWith.value) return '';
  if (text === '') return required || rule?.required ? 'is required' : '';
  const [shownText, shownRuleOf] = src.shown(id);
  return ruleProblem(shownRuleOf ?? { type: 'number' }, Number(String(shownText).trim()));
}

function numberOf(src, id, options = {}) {
  const problem = fieldProblem(src, id, options);
  if (problem) throw new InputError(id, problem);
  const text = String(src.value(id)).trim();
  return text === '' ? undefined : Number(text);
}

function readObject(src, prefix, defs) {
  const out = {};
  for (const [key] of defs) {
    const v = numberOf(src, `${prefix}-${key}`);
    if (v !== undefined) out[key] = v;
  }
  return out;
}

function readAtmosphere(src) {
  const day = src.value('c-atmosphere') || 'standard';
  if (day !== 'temperature') return { day };
  return { day, temperature_F: numberOf(src, 'c-temperature_F', { required: true }) };
}

function readConditions(src) {
  const c = {};
  const weight = numberOf(src, 'c-weight_lb');
  if (weight !== undefined) c.weight_lb = weight;
  Object.assign(c, readSite(src, (id) => numberOf(src, id)));
  c.atmosphere = readAtmosphere(src);
  return c;
}

// The rule set of both phases: the 1973 rules (the default, left out) or far-25.
function readStandard(src) {
  const standard = src.value('rules-standard');
  return standard && standard !== 'milstol-1973' ? { standard } : {};
}

function readAccuracy(src) {
  const mode = src.value('a-mode') || 'faithful';
  if (mode !== 'converged') return { mode };
  const tolerance = numberOf(src, 'a-tolerance');
  return tolerance === undefined ? { mode } : { mode, tolerance };
}

// The weight-limit query's own fields; a phase without its distance available
// is not asked. A distance the runway declares (TORA, LDA) is the phase's
// distance available in place of the field's own (`declared[phase]`).
function readLimits(src, distances = {}) {
  const own = { takeoff: distances.takeoff_run_available_ft, landing: distances.landing_distance_available_ft };
  const declared = Object.fromEntries(PHASE_LIST.map((p) => [p, own[p] !== undefined]));
  const replaced = new Set(PHASE_LIST.filter((p) => declared[p]).map((p) => PHASES[p].available));
  const out = readObject(src, 'w', LIMITS.filter(([key]) => !replaced.has(key)));
  for (const p of PHASE_LIST) if (declared[p]) out[PHASES[p].available] = own[p];
  const asked = PHASE_LIST.filter((p) => out[PHASES[p].available] !== undefined);
  if (asked.length)
    for (const key of ['min_weight_lb', 'max_weight_lb']) if (out[key] === undefined) throw new InputError(`w-${key}`, 'is required for a weight limit');
  return { ...out, asked, declared };
}

const DAYS = new Set(ATMOSPHERES.map(([day]) => day).filter((d) => d !== 'temperature'));

// "hot, standard, 95 °F" -> atmospheres; empty -> the conditions' own.
function readAtmospheres(src, own) {
  const text = String(src.value('s-atmospheres')).trim();
  if (!text) return [own];
  const list = text.split(/[,;]+/).map((t) => t.trim()).filter(Boolean).map((t) => {
    const day = t.toLowerCase().replace(/\s+day$/, '');
    if (DAYS.has(day)) return { day };
    const celsius = /°?\s*C$/i.test(t);
    const v = Number(t.replace(/\s*°?\s*[FC]$/i, ''));
    if (t !== '' && Number.isFinite(v)) return { day: 'temperature', temperature_F: celsius ? fromOtherUnit('temperature', v) : v };
    throw new InputError('s-atmospheres', `"${t}" is neither a day (${[...DAYS].join(', ')}) nor a temperature in °F or °C`);
  });
  if (list.length > 6) throw new InputError('s-atmospheres', 'at most 6 atmospheres');
  return list;
}

function readSweep(src, ownAtmosphere) {
  const from = numberOf(src, 's-weight_from', { required: true });
  const to = numberOf(src, 's-weight_to', { required: true });
  const step = numberOf(src, 's-weight_step', { required: true });
  if (!(step > 0)) throw new InputError('s-weight_step', 'must be more than 0');
  if (to < from) throw new InputError('s-weight_to', 'must not be below the first weight');
  const weights = [];
  for (let w = from; w <= to + step * 1e-9; w += step) weights.push(Math.round(w * 1000) / 1000);
  if (weights.length > 200) throw new InputError('s-weight_step', `gives ${weights.length} weights; at most 200`);
  const text = String(src.value('s-altitudes')).trim();
  if (!text) throw new InputError('s-altitudes', 'is required');
  const altitudes = text.split(/[\s,;]+/).filter(Boolean).map(Number);
  if (altitudes.some((a) => !Number.isFinite(a))) throw new InputError('s-altitudes', 'must be numbers separated by commas');
  if (altitudes.length > 8) throw new InputError('s-altitudes', 'at most 8 altitudes');
  return { weights, altitudes, atmospheres: readAtmospheres(src, ownAtmosphere) };
}

// A whole case: `base` (aircraft, conditions, each phase's rules, accuracy,
// weight-limit query) and the weight sweep. The landing flies its own
// aircraft when one is chosen (a deck's landing run), else the takeoff's.
export function readCase(src = formSource) {
  const conditions = readConditions(src);
  const standard = readStandard(src);
  const base = {
    aircraft_id: src.value('aircraft'),
    landing_aircraft_id: src.value('landing-aircraft') || src.value('aircraft'),
    conditions,
    ...Object.fromEntries(PHASE_LIST.map((p) => [PHASES[p].rulesKey, { ...readObject(src, PHASES[p].prefix, PHASES[p].defs), ...standard }])),
    accuracy: readAccuracy(src),
    limits: readLimits(src, conditions.runway?.distances),
  };
  return { base, sweep: readSweep(src, base.conditions.atmosphere) };
}
