// The form's fields: their definitions, building them and which of them show.
import { $ } from './dom.js';
import { rangeText } from './checks.js';

// The form's fields: [key, label, listing name, unit, default (placeholder),
// prefilled value, hint]. Labels, listing names, units and defaults come from
// the server's field lists (GET /v1/schema/fields, the same lists that check
// a request); what the page adds is the order it shows them in, the sample
// case's values and a few hints.
export const CONDITIONS = [];
export const TAKEOFF = [];
export const LANDING = [];
export const ACCURACY = [];

// [list, the schema's name, the form's key (when it differs), prefilled value, hint]
const FORM = {
  conditions: [
    ['conditions', 'weight_lb'],
    ['conditions', 'runway_altitude_ft'],
    ['atmosphere', 'day', 'atmosphere', 'standard'],
    ['atmosphere', 'temperature_F'],
    ['conditions', 'headwind_kt', null, null, 'equivalent airspeed; negative for a tailwind'],
  ],
  takeoff: [
    ['takeoff_rules', 'vmcg_kt', null, 65],
    ['takeoff_rules', 'vmca_kt', null, 85],
    ['takeoff_rules', 'flap_deg', null, 25],
    ...['liftoff_speed_ratio', 'liftoff_load_factor_increment', 'rotation_rate_dps', 'rolling_friction',
      'braking_friction', 'reaction_time_s', 'braking_delay_s'].map((n) => ['takeoff_rules', n]),
  ],
  landing: [
    ['landing_rules', 'flap_deg', null, 50],
    ['landing_rules', 'max_sink_rate_fps', null, 12],
    ...['obstacle_height_ft', 'glide_slope_deg', 'approach_speed_ratio', 'obstacle_load_factor_increment',
      'touchdown_load_factor_increment', 'rotation_rate_dps', 'brake_delay_s', 'dumper_delay_s', 'reverse_delay_s',
      'rolling_friction', 'braking_friction', 'vmcg_kt', 'vmca_kt'].map((n) => ['landing_rules', n]),
  ],
  accuracy: [
    ['accuracy', 'mode', null, 'faithful'],
    ['accuracy', 'tolerance', null, null, 'relative local error per step, 1e-12 to 1e-3'],
  ],
};
const LABELS = { landing_rules: { rotation_rate_dps: 'Nosedown rate' } };

// The server's rule of each form field, by its input id ("t-flap_deg"), for
// checking what is typed.
export const RULES = {};

// Fetches the field lists and fills the form's definitions from them.
export async function loadFieldSchema(fetchJson) {
  const schema = await fetchJson('/v1/schema/fields');
  const ids = {}; // "list.name" -> input id, for the rules that apply only with another field's value
  const fill = (target, prefix, rows) => {
    for (const [list, name, key, value, hint] of rows) {
      const f = schema[list].find((x) => x.name === name);
      if (!f) throw new Error(`the server lists no ${list}.${name}`);
      const label = LABELS[list]?.[name] ?? f.label;
      target.push([key ?? name, label, f.listing, f.unit, f.required ? 'required' : f.default, value ?? null, hint]);
      const id = `${prefix}-${key ?? name}`;
      ids[`${list}.${name}`] = id;
      RULES[id] = { ...f, list };
    }
  };
  fill(CONDITIONS, 'c', FORM.conditions);
  fill(TAKEOFF, 't', FORM.takeoff);
  fill(LANDING, 'l', FORM.landing);
  fill(ACCURACY, 'a', FORM.accuracy);
  for (const rule of Object.values(RULES)) {
    const [[field, value] = []] = Object.entries(rule.only_with || {});
    if (field) rule.onlyWith = { id: ids[`${rule.list}.${field}`], value };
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
  ['atmospheres', 'Atmospheres', '', '', 'as above', '', 'days or temperatures in °F, e.g. hot, standard, 95'],
];
export const ATMOSPHERES = [
  ['standard', 'Standard day (1962 US)'],
  ['tropic', 'MIL-STD-210A tropic day'],
  ['polar', 'MIL-STD-210A polar day'],
  ['hot', 'MIL-STD-210A hot day'],
  ['cold', 'MIL-STD-210A cold day'],
  ['temperature', 'Temperature (°F)'],
];
const ACCURACY_MODES = [
  ['faithful', 'Faithful: the 1973 program'],
  ['converged', 'Converged: error-controlled'],
];
const CHOICES = { atmosphere: ATMOSPHERES, mode: ACCURACY_MODES };
const TEXT_FIELDS = new Set(['altitudes', 'atmospheres']);

export function buildFields(containerId, prefix, defs) {
  const box = $(containerId);
  for (const [key, label, code, unit, def, value, hint] of defs) {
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
      hidden.textContent = ` (${unit})`;
      lab.append(hidden);
    }
    let input;
    if (CHOICES[key]) {
      input = document.createElement('select');
      for (const [v, text] of CHOICES[key]) input.add(new Option(text, v));
      row.classList.add('wide');
    } else {
      input = document.createElement('input');
      input.type = TEXT_FIELDS.has(key) ? 'text' : 'number';
      if (TEXT_FIELDS.has(key)) row.classList.add('text');
      if (input.type === 'number') input.step = 'any';
      input.inputMode = 'decimal';
      input.placeholder = typeof def === 'number' ? String(def) : def;
      if (typeof def === 'number') input.title = `Listing default: ${def}${unit ? ' ' + unit : ''}`;
    }
    input.id = id;
    input.name = id;
    input.dataset.testid = id;
    input.dataset.default = value ?? '';
    if (value !== null && value !== undefined) input.value = value;
    const u = document.createElement('span');
    u.className = 'unit';
    u.textContent = unit;
    const msg = document.createElement('div');
    msg.className = 'field-error';
    msg.id = `${id}-error`;
    row.append(lab, input, u, msg);
    const described = [msg.id];
    if (hint) {
      const h = document.createElement('div');
      h.className = 'hint';
      h.id = `${id}-hint`;
      h.textContent = hint;
      row.append(h);
      described.push(h.id);
    }
    input.setAttribute('aria-describedby', described.join(' '));
    lab.dataset.fieldName = `${label}${unit ? ` (${unit})` : ''}`;
    if (RULES[id] && rangeText(RULES[id])) input.title = `${input.title ? `${input.title}. ` : ''}Allowed: ${rangeText(RULES[id])}`;
    box.append(row);
  }
}

export function syncVisibility() {
  $('c-temperature_F-row').hidden = $('c-atmosphere').value !== 'temperature';
  $('a-tolerance-row').hidden = $('a-mode').value !== 'converged';
}
