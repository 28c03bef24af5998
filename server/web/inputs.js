// Reading the form into request bodies; a bad input throws an InputError.
import { $ } from './dom.js';
import { LIMITS, ATMOSPHERES } from './fields.js';
import { PHASES, PHASE_LIST } from './phases.js';

export class InputError extends Error {
  constructor(inputId, message) {
    super(message);
    this.inputId = inputId;
  }
}

function numberOf(id, { required = false } = {}) {
  const input = $(id);
  if (input.validity && input.validity.badInput) throw new InputError(id, 'is not a number');
  const text = input.value.trim();
  if (text === '') {
    if (required) throw new InputError(id, 'is required');
    return undefined;
  }
  return Number(text);
}

export function readObject(prefix, defs) {
  const out = {};
  for (const [key] of defs) {
    const v = numberOf(`${prefix}-${key}`);
    if (v !== undefined) out[key] = v;
  }
  return out;
}

function readAtmosphere() {
  const day = $('c-atmosphere').value;
  if (day !== 'temperature') return { day };
  const t = numberOf('c-temperature_F');
  return t === undefined ? { day } : { day, temperature_F: t };
}

export function readConditions() {
  const c = {};
  const w = numberOf('c-weight_lb');
  if (w !== undefined) c.weight_lb = w;
  const h = numberOf('c-runway_altitude_ft');
  if (h !== undefined) c.runway_altitude_ft = h;
  const v = numberOf('c-headwind_kt');
  if (v !== undefined) c.headwind_kt = v;
  c.atmosphere = readAtmosphere();
  return c;
}

export function readAccuracy() {
  const mode = $('a-mode').value;
  if (mode !== 'converged') return { mode };
  const tolerance = numberOf('a-tolerance');
  return tolerance === undefined ? { mode } : { mode, tolerance };
}

// The weight-limit query's own fields; a phase without its distance available is not asked.
export function readLimits() {
  const out = readObject('w', LIMITS);
  const asked = PHASE_LIST.filter((p) => out[PHASES[p].available] !== undefined);
  if (asked.length)
    for (const key of ['min_weight_lb', 'max_weight_lb']) if (out[key] === undefined) throw new InputError(`w-${key}`, 'is required for a weight limit');
  return { ...out, asked };
}

const DAYS = new Set(ATMOSPHERES.map(([day]) => day).filter((d) => d !== 'temperature'));

// "hot, standard, 95 °F" -> atmospheres; empty -> the conditions' own.
function readAtmospheres(own) {
  const text = $('s-atmospheres').value.trim();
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

export function readSweep() {
  const from = numberOf('s-weight_from', { required: true });
  const to = numberOf('s-weight_to', { required: true });
  const step = numberOf('s-weight_step', { required: true });
  if (!(step > 0)) throw new InputError('s-weight_step', 'must be > 0');
  if (to < from) throw new InputError('s-weight_to', 'must not be below the first weight');
  const weights = [];
  for (let w = from; w <= to + step * 1e-9; w += step) weights.push(Math.round(w * 1000) / 1000);
  if (weights.length > 200) throw new InputError('s-weight_step', `gives ${weights.length} weights; at most 200`);
  const text = $('s-altitudes').value.trim();
  if (!text) throw new InputError('s-altitudes', 'is required');
  const altitudes = text.split(/[\s,;]+/).filter(Boolean).map(Number);
  if (altitudes.some((a) => !Number.isFinite(a))) throw new InputError('s-altitudes', 'must be numbers separated by commas');
  if (altitudes.length > 8) throw new InputError('s-altitudes', 'at most 8 altitudes');
  return { weights, altitudes, atmospheres: readAtmospheres(readAtmosphere()) };
}
