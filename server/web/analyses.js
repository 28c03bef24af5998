// The weight limit and sensitivities panels.
import { $, setText } from './dom.js';
import { fmt, lb } from './format.js';
import { PHASES, PHASE_LIST } from './phases.js';
import { lengthUnit, quantityNumber, quantityText } from './units.js';

// The weight limit's distances come in ft: shown, with their unit, to a tenth of the length unit chosen;
// the distance available to its whole unit.
const length = (v) => quantityText('length', v, 1);
const available = (v) => quantityText('length', v, 0);


const cap = (s) => s.charAt(0).toUpperCase() + s.slice(1);
const words = (s) => String(s || '').replaceAll('_', ' ');

export function accuracyText(a) {
  return a && a.mode === 'converged' ? `converged, tolerance ${a.tolerance}` : 'faithful 1973';
}

// The accuracy mode that answered, as the response echoes it.
export function showAccuracy(id, accuracy) {
  const e = $(id);
  e.textContent = accuracy ? accuracyText(accuracy) : '';
  e.dataset.mode = accuracy ? accuracy.mode : '';
  e.title = !accuracy ? '' : accuracy.mode === 'converged'
    ? 'Adaptive error-controlled integration, exact events, balance closed to 0.01 ft'
    : 'The 1973 program: its fixed-step integration and balancing';
}

export function clearLimit(phase, message = '') {
  const box = $(`${phase}-limit`);
  box.dataset.status = '';
  $(`${phase}-limit-lb`).dataset.value = '';
  setText(`${phase}-limit-lb`, '—');
  setText(`${phase}-limit-sub`, '');
  setText(`${phase}-limit-binding`, '');
  $(`${phase}-limit-binding`).dataset.binding = '';
  setText(`${phase}-limit-msg`, message);
  $(`${phase}-limit-msg`).className = 'limit-msg';
}

// A declared distance that binds: [the distance held against it, its name], by rule set (far-25 or not).
const DECLARED = {
  takeoff_run_available: (far25) => [far25 ? 'takeoff run' : 'balanced field length', 'TORA'],
  takeoff_distance_available: () => ['takeoff distance', 'TODA'],
  accelerate_stop_distance_available: () => ['accelerate-stop distance', 'ASDA'],
  landing_distance_available: (far25) => [far25 ? 'required landing distance' : 'total landing distance', 'LDA'],
};

// The binding constraint in plain words. `resp` echoes the query (range, distance, climb rate).
function bindingText(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  const none = w.status === 'none_fits';
  const lead = none ? 'Nothing fits because of' : 'Limited by';
  const heavier = none ? `even at ${lb(w.next_weight_lb ?? resp.min_weight_lb)} lb` : 'any heavier and';
  const avail = `${available(resp[P.available])} available`;
  switch (w.binding_constraint) {
    case 'field_length':
      return `${lead} the ${phase === 'takeoff' ? 'runway length' : 'landing distance'}: ${heavier} the ${P.distanceName} ` +
        `${none ? 'exceeds' : 'would exceed'} the ${avail}.`;
    case 'climb_rate':
      return `${lead} the climb rate: ${heavier} the engine-out climb rate at liftoff ${none ? 'is' : 'would be'} below ` +
        `the ${lb(resp.min_climb_rate_fpm)} ft/min minimum.`;
    case 'max_weight':
      return `Limited by the top of the range searched: every weight up to ${lb(resp.max_weight_lb)} lb fits.`;
    case 'solver_status':
      return `${lead} the program: ${heavier} the ${phase} has no valid solution ` +
        `(it ends "${words(w.binding_status)}").`;
    case 'climb_gradient':
      return `${lead} the climb: ${heavier} the engine-out second-segment gradient ${none ? 'is' : 'would be'} below the far-25 minimum, or the climb would not reach the screen.`;
    case 'crosswind':
      return 'Nothing fits: the reported crosswind is beyond the aircraft\'s crosswind limit.';
    default:
      if (DECLARED[w.binding_constraint]) {
        const [what, name] = DECLARED[w.binding_constraint](resp.rules?.standard === 'far-25');
        const also = (w.binding_limits || []).slice(1).map((b) => DECLARED[b]?.(true)[1]).filter(Boolean);
        return `${lead} the ${name}: ${heavier} the ${what} ${none ? 'exceeds' : 'would exceed'} it${also.length ? ` (the ${also.join(' and ')} bind too)` : ''}.`;
      }
      return `${lead} ${words(w.binding_constraint)}.`;
  }
}

function limitMessage(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  const d = w[P.distance], next = w[P.next];
  switch (w.status) {
    case 'none_fits':
      return `No weight from ${lb(resp.min_weight_lb)} to ${lb(resp.max_weight_lb)} lb fits` +
        (w.binding_constraint === 'field_length' && next != null ? `: at ${lb(w.next_weight_lb)} lb the ${P.distanceName} is ${length(next)}.` : '.');
    case 'max_weight_fits':
      return `Every weight in the range fits: at ${lb(w.weight_lb)} lb the ${P.distanceName} is ${length(d)}, ` +
        `${length(w.margin_ft)} inside the ${P.availableName}. Raise the heaviest weight searched to find the limit.`;
    case 'deadline_exceeded':
      return `The server's compute deadline ended the search: ${w.weight_lb != null ? `${lb(w.weight_lb)} lb is the heaviest weight known to fit so far` : 'no weight is known to fit'}.`;
    default:
      if (w.distance_jumps)
        return `No weight puts the field within a foot: the ${P.distanceName} jumps from ${quantityNumber('length', d, 1)} to ${length(next)} ` +
          `at ${lb(w.next_weight_lb)} lb (${P.jumpCause}).`;
      return '';
  }
}

export function renderLimit(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  $(`${phase}-limit`).dataset.status = w.status;
  const value = $(`${phase}-limit-lb`);
  value.textContent = w.weight_lb == null ? '—' : lb(w.weight_lb);
  value.dataset.value = w.weight_lb ?? '';
  const d = w[P.distance];
  // Under far-25 several declared distances bind at once: the result's far-25 checks hold each; there is no one margin.
  const against = w[P.available] == null ? '' : ` of the ${available(w[P.available])} available: margin ${length(w.margin_ft)}`;
  setText(`${phase}-limit-sub`, d == null ? '' : `${cap(P.distanceName)} ${length(d)}${against}; ${w.solver_runs} solver runs`);
  setText(`${phase}-limit-binding`, bindingText(phase, resp));
  $(`${phase}-limit-binding`).dataset.binding = w.binding_constraint;
  const message = limitMessage(phase, resp);
  setText(`${phase}-limit-msg`, message);
  $(`${phase}-limit-msg`).className = `limit-msg${message ? ' warn' : ''}`;
  showAccuracy('limit-accuracy', resp.accuracy);
}

// [key, row label, value field, unit after the distance's, step field, step unit, step decimals]. The
// first four are the 1973 program's; a reported wind replaces the headwind by
// the wind's speed, and a runway adds its slope and its surface report. The
// distances come in ft and show in the length unit chosen; so does the
// altitude's step, and its "per 1,000 ft" becomes "per 1,000 m" (the figure, a
// length per length, is the same number). The other inputs keep their units.
const SENSITIVITIES = [
  ['weight', 'Weight', 'ft_per_1000_lb', 'per 1,000 lb', 'step_lb', 'lb', 0],
  ['runway_altitude', 'Runway altitude', 'ft_per_1000_ft', 'per 1,000 ft', 'step_ft', 'ft', 0],
  ['temperature', 'Temperature', 'ft_per_deg_F', 'per °F', 'step_deg_F', '°F', 1],
  ['headwind', 'Headwind', 'ft_per_kt', 'per kt', 'step_kt', 'kt', 1],
  ['wind_speed', 'Wind speed', 'ft_per_kt', 'per kt', 'step_kt', 'kt', 1],
  ['runway_slope', 'Runway slope', 'ft_per_percent', 'per % uphill', 'step_percent', '%', 1],
  ['surface', 'Surface report', 'ft_against_dry', 'against dry', null, '', 0],
];
const PER_LENGTH = new Set(['runway_altitude']); // a step in ft: shown, like the distance, in the unit chosen

// A row's unit in the length unit chosen ("m per 1,000 lb"), and its value and step from the API's ft.
function sensitivityUnits(key, unit, stepUnit, stepDecimals) {
  const L = lengthUnit();
  if (!PER_LENGTH.has(key)) return { unit: `${L.name} ${unit}`, value: L.of, step: (v) => v, stepUnit, stepDecimals };
  const converted = L.name !== 'ft';
  return {
    unit: `${L.name} ${unit.replace(/ft$/, L.name)}`, value: (v) => v, step: L.of, stepUnit: L.name, stepDecimals: converted ? 1 : stepDecimals,
  };
}

// Names the length unit chosen in every row's unit.
export function labelSensitivities() {
  for (const [key, , , unit, , stepUnit, decimals] of SENSITIVITIES) setText(`sens-${key}-unit`, `(${sensitivityUnits(key, unit, stepUnit, decimals).unit})`);
}
const THE_1973_FOUR = new Set(['weight', 'runway_altitude', 'temperature', 'headwind']);

// A row shows when either phase's answer has its figure (the 1973 four before any answer).
function showRows() {
  for (const [key] of SENSITIVITIES)
    $(`sens-${key}-row`).hidden = !PHASE_LIST.some((p) => $(`sens-${p}-${key}-cell`).dataset.present === 'true');
}

export function buildSensitivityRows() {
  const body = $('sens-rows');
  for (const [key, label] of SENSITIVITIES) {
    const tr = document.createElement('tr');
    tr.id = `sens-${key}-row`;
    const th = document.createElement('th');
    th.scope = 'row';
    th.append(label, ' ');
    const u = document.createElement('small');
    u.id = `sens-${key}-unit`;
    th.append(u);
    tr.append(th);
    for (const phase of PHASE_LIST) {
      const td = document.createElement('td');
      td.id = `sens-${phase}-${key}-cell`;
      const b = document.createElement('b');
      b.id = `sens-${phase}-${key}`;
      b.dataset.testid = b.id;
      b.textContent = '—';
      const how = document.createElement('div');
      how.className = 'how';
      how.id = `sens-${phase}-${key}-how`;
      const flag = document.createElement('div');
      flag.className = 'flag';
      flag.id = `sens-${phase}-${key}-flag`;
      flag.dataset.testid = 'sens-flag';
      td.append(b, how, flag);
      td.dataset.present = String(THE_1973_FOUR.has(key));
      tr.append(td);
    }
    body.append(tr);
  }
  labelSensitivities();
  showRows();
}

const signed = (v, decimals) => (v > 0 ? '+' : '') + fmt(v, decimals);

export function clearSensitivities(phase) {
  setText(`sens-${phase}-base`, '');
  for (const [key] of SENSITIVITIES) {
    setText(`sens-${phase}-${key}`, '—');
    setText(`sens-${phase}-${key}-how`, '');
    setText(`sens-${phase}-${key}-flag`, '');
    const cell = $(`sens-${phase}-${key}-cell`);
    cell.dataset.valid = '';
    cell.dataset.spansJump = '';
    cell.dataset.present = String(THE_1973_FOUR.has(key));
  }
  showRows();
}

export function renderSensitivities(phase, resp) {
  const P = PHASES[phase];
  const base = resp.base;
  setText(`sens-${phase}-base`, `${P.title} at ${lb(resp.conditions?.weight_lb)} lb: ${P.distanceName} ` +
    `${base.valid ? length(base[P.distance]) : 'none'} (${words(base.status)}), ${resp.solver_runs} solver runs.`);
  labelSensitivities();
  for (const [key, , valueKey, unit, stepKey, apiStepUnit, apiDecimals] of SENSITIVITIES) {
    const { value, step: stepOf, stepUnit, stepDecimals: decimals } = sensitivityUnits(key, unit, apiStepUnit, apiDecimals);
    const s = resp.sensitivities[key];
    const cell = $(`sens-${phase}-${key}-cell`);
    cell.dataset.present = String(Boolean(s));
    if (!s) {
      for (const part of ['', '-how', '-flag']) setText(`sens-${phase}-${key}${part}`, part ? '' : '—');
      continue;
    }
    cell.dataset.valid = String(s.valid);
    cell.dataset.spansJump = String(s.spans_jump);
    setText(`sens-${phase}-${key}`, s[valueKey] == null ? '—' : signed(value(s[valueKey]), 2));
    const step = stepOf(s[stepKey]);
    const sign = s.scheme === 'central' ? '±' : step < 0 ? '−' : '+';
    setText(`sens-${phase}-${key}-how`, stepKey ? `${s.scheme} difference, ${sign}${fmt(Math.abs(step), decimals)} ${stepUnit}` : 'the same runway dry, compared');
    const flag = $(`sens-${phase}-${key}-flag`);
    flag.replaceChildren();
    const what = !s.valid ? 'not valid' : s.spans_jump ? 'spans a jump' : '';
    if (what) {
      const badge = document.createElement('strong');
      badge.textContent = what;
      flag.append(badge, s.note ? `: ${s.note}` : '');
    }
  }
  showRows();
  showAccuracy('sens-accuracy', resp.accuracy);
}
