// The takeoff and landing summaries. Their distances come in ft and are shown
// in the length unit chosen (the labels beside them say which).
import { $, setText } from './dom.js';
import { fmt, kt, sec, deg } from './format.js';
import { quantityNumber, quantityText } from './units.js';

// A distance in ft, shown to a tenth of the length unit chosen.
const length = (v) => quantityNumber('length', v, 1);

export const STATUS_OK = new Set(['balanced', 'balanced_at_vmcg', 'ok']);

export function setStatus(id, status) {
  const e = $(id);
  e.textContent = status.replaceAll('_', ' ');
  e.dataset.status = status;
  e.className = `status ${STATUS_OK.has(status) ? 'good' : 'bad'}`;
}

function renderWarnings(id, warnings) {
  const box = $(id);
  box.replaceChildren();
  const loud = warnings.filter((w) => w.severity !== 'info');
  const info = warnings.filter((w) => w.severity === 'info');
  const item = (w) => {
    const li = document.createElement('li');
    li.className = `msg ${w.severity}`;
    li.dataset.code = w.code;
    const sev = document.createElement('span');
    sev.className = 'sev';
    sev.textContent = w.severity;
    const code = document.createElement('code');
    code.textContent = w.code;
    const m = document.createElement('span');
    m.textContent = w.message;
    li.append(sev, code, m);
    return li;
  };
  if (loud.length) {
    const ul = document.createElement('ul');
    ul.className = 'loud';
    loud.forEach((w) => ul.append(item(w)));
    box.append(ul);
  }
  if (info.length) {
    const d = document.createElement('details');
    const s = document.createElement('summary');
    s.textContent = `Program messages (${info.length})`;
    const ul = document.createElement('ul');
    info.forEach((w) => ul.append(item(w)));
    d.append(s, ul);
    box.append(d);
  }
}

const TAKEOFF_FIGURES = ['v1-kt', 'vr-kt', 'vlof-kt', 'vstall-kt', 'balanced-field-ft', 'balance-iterations', 'continued-distance-ft',
  'continued-time-s', 'aborted-distance-ft', 'aborted-time-s', 'seg-v1-ft', 'seg-v1-s', 'seg-vr-ft', 'seg-vr-s', 'seg-rot-ft',
  'seg-rot-s', 'seg-stop-ft', 'seg-stop-s'];
const LANDING_FIGURES = ['approach-speed-kt', 'landing-stall-kt', 'glide-slope-deg', 'landing-total-ft', 'landing-total-s', 'landing-air-ft',
  'landing-air-s', 'landing-ground-ft', 'landing-ground-s', 'nosedown-ft', 'nosedown-s', 'braking-ft', 'braking-s'];

// Why a run has no valid figures, in words, by the status it ended with.
export const WHY = {
  not_run: 'there is no answer: see the problem above.',
  not_balanced: 'The program could not balance the continued and aborted takeoffs in 20 iterations, so there is no V1 and no balanced field length.',
  liftoff_attitude_negative: 'The aircraft would lift off with its nose below the horizon: there is no valid liftoff at these conditions.',
  liftoff_speed_not_found: 'No liftoff speed meets the ground rules (liftoff speed ratio, VMCA, the alpha limit) at these conditions.',
  nosewheel_first: 'The aircraft would touch down nosewheel first (pitch attitude below zero): there is no valid landing at these conditions.',
  gamma_not_negative: 'No descending approach meets the rules (glide slope and maximum sink rate) at these conditions.',
  approach_speed_not_found: 'No approach speed meets the alpha and attitude limits at these conditions.',
  trim_failed: 'The aircraft cannot be trimmed at these conditions.',
  integration_limit: 'The run reached the program\'s integration limit before it ended: the aircraft is too heavy, or has too little thrust, for these conditions.',
  deadline_exceeded: 'The server\'s compute deadline stopped the run before it finished.',
  screen_not_reached: 'With an engine failed the climb does not reach the screen height: there is no far-25 takeoff at these conditions.',
};

// Why a run has no answer, in words: the status's sentence, or the status itself.
export const whyText = (status) => WHY[status] || `the run ended "${status.replaceAll('_', ' ')}"`;

function showWhy(phase, status) {
  const e = $(`${phase}-why`);
  const failed = status && !STATUS_OK.has(status);
  e.textContent = failed ? `No valid ${phase}: ${whyText(status)} None of its figures is shown.` : '';
  $(`${phase}-card`).dataset.failed = String(Boolean(failed));
}

export function clearTakeoff() {
  for (const id of TAKEOFF_FIGURES) setText(id, '—');
  setText('takeoff-facts', '');
  showWhy('takeoff', '');
  showClimb(null);
  $('takeoff-warnings').replaceChildren();
}

export function clearLanding() {
  for (const id of LANDING_FIGURES) setText(id, '—');
  setText('landing-facts', '');
  showWhy('landing', '');
  $('landing-warnings').replaceChildren();
}

// A run that ended without an answer shows no figure at all: only dashes, and why in words.
function figures(status) {
  if (STATUS_OK.has(status)) return { kt, length, sec, deg };
  const dash = () => '—';
  return { kt: dash, length: dash, sec: dash, deg: dash };
}

// The engine-out climb at liftoff, loud when it is not a climb.
function showClimb(liftoff, status) {
  const box = $('takeoff-climb');
  const rate = liftoff?.climb_rate_available_fpm;
  const shown = STATUS_OK.has(status) && Number.isFinite(rate);
  box.hidden = !shown;
  box.dataset.state = !shown ? '' : rate < 0 ? 'negative' : 'positive';
  if (!shown) return box.replaceChildren();
  const head = document.createElement('strong');
  const text = document.createElement('span');
  if (rate < 0) {
    head.textContent = `No engine-out climb at liftoff: ${fmt(rate, 0)} ft/min.`;
    text.textContent = ` With an engine failed the aircraft would descend at ${fmt(-rate, 0)} ft/min after liftoff, although the takeoff balances.`;
  } else {
    head.textContent = `Engine-out climb at liftoff: ${fmt(rate, 0)} ft/min.`;
  }
  box.replaceChildren(head, text);
}

export function renderTakeoff(resp) {
  const r = resp.result;
  const { kt, length, sec, deg } = figures(r.status);
  setStatus('takeoff-status', r.status);
  showWhy('takeoff', r.status);
  showClimb(r.liftoff, r.status);
  setText('v1-kt', kt(r.v1_kt));
  setText('vr-kt', kt(r.vr_kt));
  setText('vlof-kt', kt(r.vlof_kt));
  setText('vstall-kt', kt(r.vstall_kt));
  setText('balanced-field-ft', length(r.balanced_field_length_ft));
  setText('balance-iterations', STATUS_OK.has(r.status) ? String(r.balance_iterations) : '—');
  setText('continued-distance-ft', length(r.continued_distance_ft));
  setText('continued-time-s', sec(r.continued_time_s));
  setText('aborted-distance-ft', length(r.aborted_distance_ft));
  setText('aborted-time-s', sec(r.aborted_time_s));
  const s = r.segments;
  setText('seg-v1-ft', length(s.ground_run_to_v1_ft));
  setText('seg-v1-s', sec(s.ground_run_to_v1_s));
  setText('seg-vr-ft', length(s.v1_to_vr_ft));
  setText('seg-vr-s', sec(s.v1_to_vr_s));
  setText('seg-rot-ft', length(s.rotation_ft));
  setText('seg-rot-s', sec(s.rotation_s));
  setText('seg-stop-ft', length(s.stop_from_v1_ft));
  setText('seg-stop-s', sec(s.stop_from_v1_s));
  const lo = r.liftoff || {};
  if (!STATUS_OK.has(r.status)) setText('takeoff-facts', '');
  else setText('takeoff-facts',
    `Liftoff at ${fmt(lo.speed_factor, 2)} × ${lo.speed_reference === 'vstall' ? 'Vstall' : 'VMCA'}, alpha ${deg(lo.alpha_deg)} deg, ` +
    `CL ${fmt(lo.cl, 3)}. VMCG ${kt(r.vmcg_kt)} kt, VMCA ${kt(r.vmca_kt)} kt.`);
  renderWarnings('takeoff-warnings', r.warnings || []);
}

export function renderLanding(resp) {
  const r = resp.result;
  const { kt, length, sec, deg } = figures(r.status);
  setStatus('landing-status', r.status);
  showWhy('landing', r.status);
  setText('approach-speed-kt', kt(r.approach_speed_kt));
  setText('landing-stall-kt', kt(r.stall_speed_kt));
  setText('glide-slope-deg', deg(r.glide_slope_deg));
  setText('landing-total-ft', length(r.total_distance_ft));
  setText('landing-total-s', sec(r.total_time_s));
  setText('landing-air-ft', length(r.air_distance_ft));
  setText('landing-air-s', sec(r.air_time_s));
  setText('landing-ground-ft', length(r.ground_distance_ft));
  setText('landing-ground-s', sec(r.ground_time_s));
  const s = r.segments;
  setText('nosedown-ft', length(s.nosedown_distance_ft));
  setText('nosedown-s', sec(s.nosedown_time_s));
  setText('braking-ft', length(s.braking_distance_ft));
  setText('braking-s', sec(s.braking_time_s));
  setText('obstacle-note', `over a ${quantityText('length', resp.rules?.obstacle_height_ft ?? 50)} obstacle`);
  const td = r.touchdown || {};
  if (!STATUS_OK.has(r.status)) setText('landing-facts', '');
  else setText('landing-facts',
    `Approach at ${fmt(r.approach_speed_factor, 3)} × Vstall. Touchdown alpha ${deg(td.alpha_deg)} deg, attitude ${deg(td.theta_deg)} deg, ` +
    `sink rate ${fmt(td.sink_rate_fpm, 0)} ft/min, throttle ${fmt(td.throttle, 3)}; engine-out climb rate available ` +
    `${fmt(td.climb_rate_available_fpm, 0)} ft/min at touchdown.`);
  renderWarnings('landing-warnings', r.warnings || []);
}
