// The form's fields: their definitions, building them and which of them show.
import { $ } from './dom.js';

// [key, label, listing name, unit, default (placeholder), prefilled value, hint]
export const CONDITIONS = [
  ['weight_lb', 'Gross weight', 'WT', 'lb', 'required', null],
  ['runway_altitude_ft', 'Runway altitude', 'HF', 'ft', 0, null],
  ['atmosphere', 'Atmosphere', 'IATM', '', null, 'standard'],
  ['temperature_F', 'Temperature', 'TEMF', '°F', 'required', null],
  ['headwind_kt', 'Headwind', 'VWK', 'kt', 0, null, 'equivalent airspeed; negative for a tailwind'],
];
export const TAKEOFF = [
  ['vmcg_kt', 'VMCG, min. control ground', 'VMCGK', 'kt', 'required', 65],
  ['vmca_kt', 'VMCA, min. control air', 'VMCAK', 'kt', 0, 85],
  ['flap_deg', 'Flap deflection', 'DFLP', 'deg', 25, 25],
  ['liftoff_speed_ratio', 'Liftoff speed / VMCA', 'VSC', '', 1.05, null],
  ['liftoff_load_factor_increment', 'Liftoff load factor incr.', 'DGLO', 'g', 0.1, null],
  ['rotation_rate_dps', 'Rotation rate', 'ROTATN', 'deg/s', 8, null],
  ['rolling_friction', 'Rolling friction', 'RCOEF', '', 0.1, null],
  ['braking_friction', 'Braking friction', 'BCOEF', '', 0.3, null],
  ['reaction_time_s', 'Reaction time', 'TIMR', 's', 1, null],
  ['braking_delay_s', 'Braking delay after reaction', 'TIMB', 's', 2, null],
];
export const LANDING = [
  ['flap_deg', 'Flap deflection', 'DFLP', 'deg', 60, 50],
  ['max_sink_rate_fps', 'Max. sink rate', 'RS', 'ft/s', 10, 12],
  ['obstacle_height_ft', 'Obstacle height', 'HFOB', 'ft', 50, null],
  ['glide_slope_deg', 'Glide slope', 'GAMMA', 'deg', -7.5, null],
  ['approach_speed_ratio', 'Approach speed ratio', 'APR', '', 1.1, null],
  ['obstacle_load_factor_increment', 'Obstacle load factor incr.', 'DGTH', 'g', 0.3, null],
  ['touchdown_load_factor_increment', 'Touchdown load factor incr.', 'DGTD', 'g', 0.15, null],
  ['rotation_rate_dps', 'Nosedown rate', 'ROTATN', 'deg/s', 8, null],
  ['brake_delay_s', 'Brake delay', 'TBRK', 's', 2, null],
  ['dumper_delay_s', 'Lift dumper delay', 'TSP', 's', 2, null],
  ['reverse_delay_s', 'Reverse thrust delay', 'TREV', 's', 2, null],
  ['rolling_friction', 'Rolling friction', 'RCOEF', '', 0.1, null],
  ['braking_friction', 'Braking friction', 'BCOEF', '', 0.3, null],
  ['vmcg_kt', 'VMCG', 'VMCGK', 'kt', 0, null],
  ['vmca_kt', 'VMCA', 'VMCAK', 'kt', 0, null],
];
export const ACCURACY = [
  ['mode', 'Integration', '', '', null, 'faithful'],
  ['tolerance', 'Tolerance', '', '', 1e-8, null, 'relative local error per step, 1e-12 to 1e-3'],
];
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
    if (hint) {
      const h = document.createElement('div');
      h.className = 'hint';
      h.id = `${id}-hint`;
      h.textContent = hint;
      row.append(h);
      input.setAttribute('aria-describedby', h.id);
    }
    box.append(row);
  }
}

export function syncVisibility() {
  $('c-temperature_F-row').hidden = $('c-atmosphere').value !== 'temperature';
  $('a-tolerance-row').hidden = $('a-mode').value !== 'converged';
}
