// The form's fields: their definitions, building them and which of them show.
import { $ } from './dom.js';
import { rangeText } from './checks.js';
import { QUANTITY_OF_UNIT, registerUnitInput, inputUnit, shownNumber, shownRule, unitInput } from './units.js';

// The form's fields: [key, label, listing name, unit, default (placeholder),
// prefilled value, hint, choices]. Labels, listing names, units, defaults
// and the values of a choice come from the server's field lists
// (GET /v1/schema/fields, the same lists that check a request); what the
// page adds is the order it shows them in, the sample case's values, a few
// hints, the words of a choice and the choices that are the page's own
// (where the altitude and the wind come from, the surface report).
export const CONDITIONS = [];
export const RUNWAY = [];
export const TAKEOFF = [];
export const LANDING = [];
export const ACCURACY = [];
export const RULE_SET = [];
export const UNITS = [];

export const ATMOSPHERES = [
  ['standard', 'Standard day (1962 US)'],
  ['tropic', 'MIL-STD-210A tropic day'],
  ['polar', 'MIL-STD-210A polar day'],
  ['hot', 'MIL-STD-210A hot day'],
  ['cold', 'MIL-STD-210A cold day'],
  ['temperature', 'Temperature (OAT)'],
];
const WORDS = {
  mode: { faithful: 'Faithful: the 1973 program', converged: 'Converged: error-controlled' },
  standard: { 'milstol-1973': 'milstol-1973: the 1973 military rules', 'far-25': 'far-25: 14 CFR Part 25, 121.195 factors' },
  unit: { F: '°F', C: '°C' },
};
const ALTITUDE_SOURCES = [['pressure', 'Pressure altitude'], ['field', 'Field elevation and altimeter (QNH)']];
const WIND_KINDS = [['component', 'Headwind component (1973)'], ['reported', 'Reported wind and runway heading']];
const SURFACE_WORDS = { dry: 'Dry', wet: 'Wet (FAR 25.109(c) braking curve)', rcr: 'RCR reading (USAF, 1 to 26)', rcam: 'RCAM code (FAA, 1 to 6)', braking_friction: 'Braking friction given' };

const shown = (key, value) => ({ shownWith: [key, value] });
const REPORTED = shown('wind_kind', 'reported');

// Each row: a served field ({list, name}, with the form's `key` when it
// differs, a prefilled `value`, a `hint`, the choice it shows with,
// `required` when the page needs it there, `unit` when the list has none),
// or a choice of the page's own ({key, label, choices, value}).
const FORM = {
  conditions: [
    { list: 'conditions', name: 'weight_lb' },
    { key: 'altitude_source', label: 'Altitude from', choices: () => ALTITUDE_SOURCES, value: 'pressure' },
    { list: 'conditions', name: 'runway_altitude_ft', ...shown('altitude_source', 'pressure') },
    { list: 'field', name: 'elevation_ft', key: 'field_elevation_ft', ...shown('altitude_source', 'field') },
    { list: 'field', name: 'altimeter_setting', unit: 'inHg', hint: 'QNH', ...shown('altitude_source', 'field') },
    { list: 'atmosphere', name: 'day', key: 'atmosphere', value: 'standard', choices: () => ATMOSPHERES },
    { list: 'atmosphere', name: 'temperature_F' },
    { key: 'wind_kind', label: 'Wind', choices: () => WIND_KINDS, value: 'component' },
    { list: 'conditions', name: 'headwind_kt', hint: 'equivalent airspeed; negative for a tailwind', ...shown('wind_kind', 'component') },
    { list: 'runway', name: 'heading_deg', required: true, ...REPORTED },
    { list: 'wind', name: 'from_deg', key: 'wind_from_deg', ...REPORTED },
    { list: 'wind', name: 'speed_kt', key: 'wind_speed_kt', hint: 'true knots', ...REPORTED },
    { list: 'wind', name: 'gust_kt', key: 'wind_gust_kt', ...REPORTED },
  ],
  runway: [
    { list: 'declared_distances', name: 'takeoff_run_available_ft', hint: 'takeoff run available; a clearway or stopway needs it' },
    { list: 'declared_distances', name: 'clearway_ft', hint: 'at most half the TORA; TODA = TORA + clearway' },
    { list: 'declared_distances', name: 'stopway_ft', hint: 'ASDA = TORA + stopway' },
    { list: 'declared_distances', name: 'landing_distance_available_ft' },
    { list: 'runway', name: 'slope_percent' },
    { key: 'surface', label: 'Surface report', value: 'rules', choices: surfaceChoices },
    { list: 'surface', name: 'rcr', required: true, ...shown('surface', 'rcr') },
    { list: 'surface', name: 'rcam', required: true, ...shown('surface', 'rcam') },
    { list: 'surface', name: 'braking_friction', required: true, ...shown('surface', 'braking_friction') },
  ],
  takeoff: [
    { list: 'takeoff_rules', name: 'vmcg_kt', value: 65 },
    { list: 'takeoff_rules', name: 'vmca_kt', value: 85 },
    { list: 'takeoff_rules', name: 'flap_deg', value: 25 },
    ...['liftoff_speed_ratio', 'liftoff_load_factor_increment', 'rotation_rate_dps', 'rolling_friction',
      'braking_friction', 'reaction_time_s', 'braking_delay_s'].map((name) => ({ list: 'takeoff_rules', name })),
  ],
  landing: [
    { list: 'landing_rules', name: 'flap_deg', value: 50 },
    { list: 'landing_rules', name: 'max_sink_rate_fps', value: 12 },
    ...['obstacle_height_ft', 'glide_slope_deg', 'approach_speed_ratio', 'obstacle_load_factor_increment',
      'touchdown_load_factor_increment', 'rotation_rate_dps', 'brake_delay_s', 'dumper_delay_s', 'reverse_delay_s',
      'rolling_friction', 'braking_friction', 'vmcg_kt', 'vmca_kt'].map((name) => ({ list: 'landing_rules', name })),
  ],
  accuracy: [
    { list: 'accuracy', name: 'mode' },
    { list: 'accuracy', name: 'tolerance', hint: 'relative local error per step, 1e-12 to 1e-3' },
  ],
  ruleSet: [{ list: 'takeoff_rules', name: 'standard' }],
  // The units shown and typed (the API's own are the defaults): lengths are the page's choice, the others the API's.
  units: [
    { key: 'length', label: 'Lengths', choices: () => [['ft', 'ft'], ['m', 'm']], value: 'ft' },
    { list: 'temperature', name: 'unit', key: 'temperature', label: 'Temperatures' },
    { list: 'field', name: 'unit', key: 'pressure', label: 'Altimeter setting' },
  ],
};
const LABELS = { landing_rules: { rotation_rate_dps: 'Nosedown rate' } };

// The surface report's choices: none (the rules' friction), the served conditions, and each served reading.
function surfaceChoices(schema) {
  const list = schema.surface;
  const conditions = list.find((f) => f.name === 'condition').enum.map((v) => [v, SURFACE_WORDS[v] || v]);
  const readings = list.filter((f) => f.type === 'number').map((f) => [f.name, SURFACE_WORDS[f.name] || f.label]);
  return [['rules', 'None: the rules\' braking friction'], ...conditions, ...readings];
}

// The server's rule of each form field, by its input id ("t-flap_deg"), for
// checking what is typed; `onlyWith` when it applies only with a choice.
export const RULES = {};
const SHOWN_WITH = {}; // input id -> {id, value}: the choice a row shows with (its rule's or the page's)

// Fetches the field lists and fills the form's definitions from them.
export async function loadFieldSchema(fetchJson) {
  const schema = await fetchJson('/v1/schema/fields');
  const ids = {}; // "list.name" -> input id, for the rules that apply only with another field's value
  const fill = (target, prefix, rows) => {
    for (const row of rows) {
      const key = row.key ?? row.name;
      const id = `${prefix}-${key}`;
      if (row.shownWith) SHOWN_WITH[id] = { id: `${prefix}-${row.shownWith[0]}`, value: row.shownWith[1] };
      if (!row.list) {
        target.push([key, row.label, '', '', '', row.value, row.hint, row.choices(schema)]);
        continue;
      }
      const f = schema[row.list].find((x) => x.name === row.name);
      if (!f) throw new Error(`the server lists no ${row.list}.${row.name}`);
      const label = row.label ?? LABELS[row.list]?.[row.name] ?? f.label;
      const required = row.required || f.required;
      const choices = row.choices?.(schema) ?? (f.enum ? f.enum.map((v) => [v, WORDS[row.name]?.[v] ?? v]) : undefined);
      target.push([key, label, f.listing, row.unit ?? f.unit, required ? 'required' : f.default, row.value ?? (choices ? f.default : null), row.hint, choices]);
      ids[`${row.list}.${row.name}`] = id;
      // A range that depends on the unit (the altimeter's): the one of the unit the page sends.
      const unit = row.unit ?? f.unit;
      if (f.type === 'number') RULES[id] = { ...f, ...f.range_by_unit?.[unit], required, unit, list: row.list };
    }
  };
  fill(UNITS, 'u', FORM.units);
  fill(CONDITIONS, 'c', FORM.conditions);
  fill(RUNWAY, 'r', FORM.runway);
  fill(TAKEOFF, 't', FORM.takeoff);
  fill(LANDING, 'l', FORM.landing);
  fill(ACCURACY, 'a', FORM.accuracy);
  fill(RULE_SET, 'rules', FORM.ruleSet);
  for (const [id, rule] of Object.entries(RULES)) {
    const [[field, value] = []] = Object.entries(rule.only_with || {});
    if (field) SHOWN_WITH[id] = { id: ids[`${rule.list}.${field}`], value };
    if (SHOWN_WITH[id]) rule.onlyWith = SHOWN_WITH[id];
  }
}
// The weight-limit search: the phase's distance available (empty: that phase is skipped) and the range searched.
export const LIMITS = [
  ['runway_length_available_ft', 'Runway length available', '', 'ft', 'skip', 3200],
  ['landing_distance_available_ft', 'Landing distance available', '', 'ft', 'skip', 1400],
  ['min_weight_lb', 'Lightest weight searched', '', 'lb', 'required', 100000],
  ['max_weight_lb', 'Heaviest weight searched', '', 'lb', 'required', 160000],
  ['min_climb_rate_fpm', 'Min. engine-out climb rate', '', 'ft/min', 'none', null, 'at liftoff; takeoff only'],
];
export const SWEEP = [
  ['weight_from', 'Weights from', '', 'lb', 'required', 110000],
  ['weight_to', 'to', '', 'lb', 'required', 150000],
  ['weight_step', 'in steps of', '', 'lb', 'required', 5000],
  ['altitudes', 'Runway altitudes', '', 'ft', 'e.g. 0, 2500, 5000', '0, 2500, 5000'],
  ['atmospheres', 'Atmospheres', '', '', 'as above', '', 'days or temperatures, e.g. hot, standard, 95 °F, 35 °C'],
];
const TEXT_FIELDS = new Set(['altitudes', 'atmospheres']);

// A distance available the runway declares takes the place of the weight limit's own.
export const DECLARED_INSTEAD = { 'w-runway_length_available_ft': 'r-takeoff_run_available_ft', 'w-landing_distance_available_ft': 'r-landing_distance_available_ft' };

const described = {}; // input id -> {label, unit, def}: what its label, unit and placeholder say

// The label's unit, the field's name in problems, its placeholder and title, in the unit shown now.
export function describeInput(id) {
  const d = described[id];
  if (!d) return;
  const unit = inputUnit(id, d.unit);
  const input = $(id);
  const row = $(`${id}-row`);
  row.querySelector('.unit').textContent = unit;
  const sr = row.querySelector('label .sr-only');
  if (sr) sr.textContent = ` (${unit})`;
  row.querySelector('label').dataset.fieldName = `${d.label}${unit ? ` (${unit})` : ''}`;
  if (input.tagName !== 'INPUT') return;
  const u = unitInput(id);
  const def = typeof d.def === 'number' && u ? shownNumber(u.quantity, d.def) : d.def;
  input.placeholder = typeof def === 'number' ? String(def) : def ?? '';
  const parts = [];
  if (typeof def === 'number') parts.push(`Listing default: ${def}${unit ? ' ' + unit : ''}`);
  const range = RULES[id] && rangeText(shownRule(id, RULES[id]));
  if (range) parts.push(`Allowed: ${range}`);
  input.title = parts.join('. ');
}

export function buildFields(containerId, prefix, defs) {
  const box = $(containerId);
  for (const [key, label, code, unit, def, value, hint, choices] of defs) {
    const id = `${prefix}-${key}`;
    const row = document.createElement('div');
    row.className = 'field';
    row.id = `${id}-row`;
    const lab = document.createElement('label');
    lab.htmlFor = id;
    lab.textContent = label;
    if (code) {
      const c = document.createElement('code');
      c.textContent = code;
      c.title = 'name in the 1973 listing';
      lab.append(' ', c);
    }
    if (unit) {
      const hidden = document.createElement('span');
      hidden.className = 'sr-only';
      lab.append(hidden);
    }
    let input;
    if (choices) {
      input = document.createElement('select');
      for (const [v, text] of choices) input.add(new Option(text, v));
      row.classList.add('wide');
    } else {
      input = document.createElement('input');
      input.type = TEXT_FIELDS.has(key) ? 'text' : 'number';
      if (TEXT_FIELDS.has(key)) row.classList.add('text');
      if (input.type === 'number') input.step = 'any';
      input.inputMode = 'decimal';
    }
    input.id = id;
    input.name = id;
    input.dataset.testid = id;
    input.dataset.default = value ?? '';
    if (value !== null && value !== undefined) input.value = value;
    const u = document.createElement('span');
    u.className = 'unit';
    const msg = document.createElement('div');
    msg.className = 'field-error';
    msg.id = `${id}-error`;
    row.append(lab, input, u, msg);
    const describedBy = [msg.id];
    if (hint) {
      const h = document.createElement('div');
      h.className = 'hint';
      h.id = `${id}-hint`;
      h.textContent = hint;
      row.append(h);
      describedBy.push(h.id);
    }
    input.setAttribute('aria-describedby', describedBy.join(' '));
    box.append(row);
    if (QUANTITY_OF_UNIT[unit]) registerUnitInput(id, QUANTITY_OF_UNIT[unit], { list: TEXT_FIELDS.has(key) });
    described[id] = { label, unit, def };
    describeInput(id);
  }
}

// Each row that applies only with a choice shows with it; a distance the runway declares hides the weight limit's own.
export function syncVisibility() {
  for (const [id, { id: choice, value }] of Object.entries(SHOWN_WITH)) $(`${id}-row`).hidden = $(choice).value !== value;
  for (const [id, declared] of Object.entries(DECLARED_INSTEAD)) $(`${id}-row`).hidden = $(declared).value.trim() !== '';
}
