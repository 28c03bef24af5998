// The unit toggles: lengths in ft or m, temperatures in °F or °C, the
// altimeter in inHg or hPa. The API keeps its own units (ft, °F, inHg): an
// input shows and takes the unit chosen, and the page converts what is typed
// into the API's unit. The value in the API's unit is the input's own (the
// link and the request carry it), so switching units changes what is shown,
// never what is sent.
import { $ } from './dom.js';

const FT_PER_M = 1 / 0.3048; // the international foot, exactly 0.3048 m
const HPA_PER_INHG = 33.8638866667; // 1 inHg = 3386.38866667 Pa (at 0 °C, standard gravity)

// Each quantity: the API's unit and the other one, with [to the API's unit, from it].
// `choice` is the toggle's value for the other unit (the API's own names: F and C, inHg and hPa).
export const QUANTITIES = {
  length: { api: 'ft', other: 'm', choice: 'm', toApi: (m) => m * FT_PER_M, fromApi: (ft) => ft / FT_PER_M, decimals: 2 },
  temperature: { api: '°F', other: '°C', choice: 'C', toApi: (c) => (c * 9) / 5 + 32, fromApi: (f) => ((f - 32) * 5) / 9, decimals: 2 },
  pressure: { api: 'inHg', other: 'hPa', choice: 'hPa', toApi: (hpa) => hpa / HPA_PER_INHG, fromApi: (inhg) => inhg * HPA_PER_INHG, decimals: 2 },
};
export const QUANTITY_OF_UNIT = { ft: 'length', '°F': 'temperature', inHg: 'pressure' };
const TOGGLE = { length: 'u-length', temperature: 'u-temperature', pressure: 'u-pressure' };

// Twelve significant digits hide the binary noise of a conversion (762 m is 2,500 ft, not 2,499.9999999999995).
const clean = (v) => Number(v.toPrecision(12));

const inputs = new Map(); // input id -> {quantity, list, apiUnit}

// The unit a quantity is shown in now.
export function unitOf(quantity) {
  const q = QUANTITIES[quantity];
  return $(TOGGLE[quantity])?.value === q.choice ? q.other : q.api;
}

const converted = (quantity) => unitOf(quantity) !== QUANTITIES[quantity].api;

// A value in the API's unit, as shown in the unit chosen (a number).
export function shownNumber(quantity, apiValue) {
  return converted(quantity) ? clean(QUANTITIES[quantity].fromApi(apiValue)) : apiValue;
}

// A value in the quantity's other unit (m, °C, hPa) in the API's unit.
export const fromOtherUnit = (quantity, v) => clean(QUANTITIES[quantity].toApi(v));

function apiNumber(quantity, shown) {
  return converted(quantity) ? fromOtherUnit(quantity, shown) : shown;
}

const format = (quantity, v) => String(Number(v.toFixed(converted(quantity) ? QUANTITIES[quantity].decimals : 6)));

// Each number of a text ("1, 2,500 5000" for a list) mapped; what is not a number is left for the reader to refuse.
function mapText(text, list, f) {
  const t = String(text).trim();
  if (t === '') return '';
  if (!list) return Number.isFinite(Number(t)) ? String(f(Number(t))) : t;
  return t.split(/[\s,;]+/).filter(Boolean).map((x) => (Number.isFinite(Number(x)) ? String(f(Number(x))) : x)).join(', ');
}

// An input that holds a quantity: `list` for a list of numbers separated by commas.
export function registerUnitInput(id, quantity, { list = false } = {}) {
  inputs.set(id, { quantity, list });
}

export const unitInput = (id) => inputs.get(id);

// An input's value in the API's unit, as text. The text shown stands for the
// value it was shown from until it is edited (so a value shown rounded is sent as it was).
export function apiText(id) {
  const e = $(id);
  const u = inputs.get(id);
  if (!e || !u) return e?.value ?? '';
  if (e.dataset.apiValue !== undefined && e.value === e.dataset.shownValue) return e.dataset.apiValue;
  return mapText(e.value, u.list, (v) => apiNumber(u.quantity, v));
}

// An input's value in the API's unit as the input would show it in the unit chosen.
export function shownTextOf(id, apiValue) {
  const u = inputs.get(id);
  const api = String(apiValue ?? '');
  return u && converted(u.quantity) ? mapText(api, u.list, (v) => format(u.quantity, shownNumber(u.quantity, v))) : api;
}

// Puts a value in the API's unit into an input, shown in the unit chosen.
export function setApiText(id, text) {
  const e = $(id);
  if (!inputs.has(id)) {
    e.value = text ?? '';
    return;
  }
  e.value = shownTextOf(id, text);
  e.dataset.apiValue = String(text ?? '');
  e.dataset.shownValue = e.value;
}

// The rule of a field as it reads in the unit shown: its bounds converted, its unit named.
export function shownRule(id, rule) {
  const u = inputs.get(id);
  if (!u || !rule || !converted(u.quantity)) return rule;
  const out = { ...rule, unit: unitOf(u.quantity), decimals: QUANTITIES[u.quantity].decimals };
  for (const k of ['minimum', 'maximum', 'exclusiveMinimum', 'exclusiveMaximum']) if (rule[k] !== undefined) out[k] = shownNumber(u.quantity, rule[k]);
  return out;
}

// The unit an input shows now ('' for one without a quantity).
export const inputUnit = (id, fallback = '') => (inputs.has(id) ? unitOf(inputs.get(id).quantity) : fallback);

// What is typed is remembered in the API's unit as it is typed, so a later switch of units keeps it.
export function watchUnits(form) {
  form.addEventListener('input', (e) => {
    const u = inputs.get(e.target.id);
    if (!u) return;
    e.target.dataset.apiValue = mapText(e.target.value, u.list, (v) => apiNumber(u.quantity, v));
    e.target.dataset.shownValue = e.target.value;
  });
}

// Shows every input with a quantity in the units chosen now (their values in the API's units unchanged),
// and names the unit chosen in every label of the page that says `data-unit="length"` (or another quantity).
export function showUnits(onRelabel) {
  for (const [id] of inputs) {
    const text = apiText(id);
    setApiText(id, text);
    onRelabel(id, inputUnit(id));
  }
  for (const e of document.querySelectorAll('[data-unit]')) e.textContent = unitOf(e.dataset.unit);
}

// The length unit chosen now, for the figures that round in the unit shown: {of: ft -> the unit shown, name}.
export const lengthUnit = () => ({ of: (ft) => shownNumber('length', ft), name: unitOf('length') });

// "2,500" or "762": a value in the API's unit, shown in the unit chosen, to `decimals` (in the unit shown).
export function quantityNumber(quantity, apiValue, decimals = 0) {
  if (!Number.isFinite(apiValue)) return '—';
  return shownNumber(quantity, apiValue).toLocaleString('en-US', { minimumFractionDigits: decimals, maximumFractionDigits: decimals });
}

// "2,500 ft" or "762 m": the same with its unit.
export function quantityText(quantity, apiValue, decimals = 0) {
  const v = quantityNumber(quantity, apiValue, decimals);
  return v === '—' ? v : `${v} ${unitOf(quantity)}`;
}
