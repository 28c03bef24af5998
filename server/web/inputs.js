// Reading a case into request bodies; a bad input throws an InputError.
// The values come from a source: the form itself, or a scenario's saved
// values (a link, or the case pinned for comparison).
import { $ } from './dom.js';
import { LIMITS, ATMOSPHERES, RULES } from './fields.js';
import { ruleProblem } from './checks.js';
import { PHASES, PHASE_LIST } from './phases.js';

export class InputError extends Error {
  constructor(inputId, message) {
    super(message);
    this.inputId = inputId;
  }
}

// The form as a source: each control's text, and whether the browser could not read it as a number.
export const formSource = {
  value: (id) => $(id)?.value ?? '',
  unreadable: (id) => Boolean($(id)?.validity?.badInput),
};

// Saved values ({input id: text}) as a source.
export function valuesSource(values) {
  return { value: (id) => values[id] ?? '', unreadable: () => false };
}

// What is wrong with one field's text, in words ('' when nothing is).
export function fieldProblem(src, id, { required = false } = {}) {
  if (src.unreadable(id)) return 'is not a number';
  const text = String(src.value(id)).trim();
  const rule = RULES[id];
  if (rule?.onlyWith && src.value(rule.onlyWith.id) !== rule.onlyWith.value) return '';
  if (text === '') return required || rule?.required ? 'is required' : '';
  return ruleProblem(rule ?? { type: 'number' }, Number(text));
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
  for (const key of ['weight_lb', 'runway_altitude_ft', 'headwind_kt']) {
    const v = numberOf(src, `c-${key}`);
    if (v !== undefined) c[key] = v;
  }
  c.atmosphere = readAtmosphere(src);
  return c;
}

function readAccuracy(src) {
  const mode = src.value('a-mode') || 'faithful';
  if (mode !== 'converged') return { mode };
  const tolerance = numberOf(src, 'a-tolerance');
  return tolerance === undefined ? { mode } : { mode, tolerance };
}

// The weight-limit query's own fields; a phase without its distance available is not asked.
function readLimits(src) {
  const out = readObject(src, 'w', LIMITS);
  const asked = PHASE_LIST.filter((p) => out[PHASES[p].available] !== undefined);
  if (asked.length)
    for (const key of ['min_weight_lb', 'max_weight_lb']) if (out[key] === undefined) throw new InputError(`w-${key}`, 'is required for a weight limit');
  return { ...out, asked };
}

const DAYS = new Set(ATMOSPHERES.map(([day]) => day).filter((d) => d !== 'temperature'));

// "hot, standard, 95 °F" -> atmospheres; empty -> the conditions' own.
function readAtmospheres(src, own) {
  const text = String(src.value('s-atmospheres')).trim();
  if (!text) return [own];
  const list = text.split(/[,;]+/).map((t) => t.trim()).filter(Boolean).map((t) => {
    const day = t.toLowerCase().replace(/\s+day$/, '');
    if (DAYS.has(day)) return { day };
    const f = Number(t.replace(/\s*°?\s*F$/i, ''));
    if (t !== '' && Number.isFinite(f)) return { day: 'temperature', temperature_F: f };
    throw new InputError('s-atmospheres', `"${t}" is neither a day (${[...DAYS].join(', ')}) nor a temperature in °F`);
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
  const base = {
    aircraft_id: src.value('aircraft'),
    landing_aircraft_id: src.value('landing-aircraft') || src.value('aircraft'),
    conditions: readConditions(src),
    ...Object.fromEntries(PHASE_LIST.map((p) => [PHASES[p].rulesKey, readObject(src, PHASES[p].prefix, PHASES[p].defs)])),
    accuracy: readAccuracy(src),
    limits: readLimits(src),
  };
  return { base, sweep: readSweep(src, base.conditions.atmosphere) };
}
