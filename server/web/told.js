// The TOLD card: one case's takeoff and landing data on one printable page.
// It is built from blocks (the inputs, the takeoff, the landing, the
// warnings); the military TOLD figures and the civil figures of the runway
// issue become more blocks when the server answers with them.
import { $ } from './dom.js';
import { fmt } from './format.js';
import { ATMOSPHERES } from './fields.js';
import { STATUS_OK, WHY } from './results.js';

const whole = (v) => fmt(v, 0);
// Speeds to the nearest knot; distances the aircraft needs rounded up, weight limits and margins down.
const knots = (v) => (Number.isFinite(v) ? `${whole(Math.round(v))} kt` : '—');
const needed = (v) => (Number.isFinite(v) ? `${whole(Math.ceil(v))} ft` : '—');
const down = (v) => Math.floor(v + 1e-9);

function dayName(a) {
  if (!a) return '';
  if (a.day === 'temperature') return `${fmt(a.temperature_F, 0)} °F`;
  return (ATMOSPHERES.find(([d]) => d === a.day) || [, a.day])[1];
}

// What a case's figures are, in numbers and words: the card and the comparison read the same summary.
export function summarize(outcome) {
  const { base } = outcome;
  const L = base.limits;
  const t = outcome.takeoff?.result;
  const l = outcome.landing?.result;
  const takeoffOk = t && STATUS_OK.has(t.status);
  const landingOk = l && STATUS_OK.has(l.status);
  const limit = (phase) => outcome.limits?.[phase]?.weight_limit ?? null;
  return {
    base,
    weight: base.conditions.weight_lb,
    takeoff: t ? {
      ok: takeoffOk, status: t.status,
      v1: t.v1_kt, vr: t.vr_kt, vlof: t.vlof_kt,
      field: t.balanced_field_length_ft, continued: t.continued_distance_ft, aborted: t.aborted_distance_ft,
      available: L.asked.includes('takeoff') ? L.runway_length_available_ft : undefined,
      climb: t.liftoff?.climb_rate_available_fpm, minClimb: L.min_climb_rate_fpm,
      limit: limit('takeoff'), warnings: t.warnings || [],
    } : null,
    landing: l ? {
      ok: landingOk, status: l.status,
      approach: l.approach_speed_kt, glide: l.glide_slope_deg, field: l.total_distance_ft,
      available: L.asked.includes('landing') ? L.landing_distance_available_ft : undefined,
      obstacle: outcome.landing.rules?.obstacle_height_ft,
      limit: limit('landing'), warnings: l.warnings || [],
    } : null,
  };
}

// "2,406 ft of 3,200 ft available: 794 ft to spare", or how far it is over.
export function marginText(field, available) {
  if (!Number.isFinite(available) || !Number.isFinite(field)) return null;
  const margin = available - field;
  const words = margin >= 0 ? `${whole(down(margin))} ft to spare` : `${whole(Math.ceil(-margin))} ft too long`;
  return { fits: margin >= 0, text: `${needed(field)} of ${whole(available)} ft available: ${words}`, margin };
}

// The weight against the field-limited weight, in words.
export function limitText(weight, w) {
  if (!w) return null;
  if (w.status === 'none_fits') return { fits: false, text: 'no weight in the range searched fits the distance available' };
  if (w.status === 'deadline_exceeded' && w.weight_lb == null) return { fits: false, text: 'the search was cut short by the compute deadline' };
  if (w.weight_lb == null) return null;
  const top = w.status === 'max_weight_fits';
  const limitLb = down(w.weight_lb);
  const under = limitLb - weight;
  const lead = `${top ? 'at least ' : ''}${whole(limitLb)} lb`;
  if (!Number.isFinite(weight)) return { fits: true, text: lead };
  return { fits: under >= 0, text: `${lead}: ${under >= 0 ? `${whole(under)} lb under` : `${whole(-under)} lb OVER`} the ${whole(weight)} lb of this case` };
}

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

// A row of label/value pairs.
function pairs(list, testPrefix) {
  const dl = el('dl', 'told-pairs');
  for (const [label, value, testid, state] of list) {
    const d = el('div', state ? `told-pair ${state}` : 'told-pair');
    const v = el('dd', '', value);
    if (testid) v.dataset.testid = `${testPrefix}-${testid}`;
    d.append(el('dt', '', label), v);
    dl.append(d);
  }
  return dl;
}

function block(title, testid) {
  const s = el('section', 'told-block');
  s.dataset.testid = testid;
  s.append(el('h3', '', title));
  return s;
}

function rulesText(rules, names) {
  return names.filter(([k]) => rules[k] !== undefined).map(([k, label, unit]) => `${label} ${fmt(rules[k], 0)}${unit}`).join(', ') || 'listing defaults';
}

function inputsBlock(s) {
  const b = block('Case', 'told-inputs');
  const c = s.base.conditions;
  const L = s.base.limits;
  const aircraft = $('aircraft').selectedOptions[0]?.textContent || s.base.aircraft_id;
  const landing = s.base.landing_aircraft_id !== s.base.aircraft_id ? ($('landing-aircraft').selectedOptions[0]?.textContent || s.base.landing_aircraft_id) : null;
  b.append(pairs([
    ['Aircraft', landing ? `${aircraft}; landing: ${landing}` : aircraft],
    ['Gross weight', `${whole(c.weight_lb)} lb`, 'weight'],
    ['Runway altitude', `${whole(c.runway_altitude_ft ?? 0)} ft`],
    ['Atmosphere', dayName(c.atmosphere)],
    ['Headwind', `${fmt(c.headwind_kt ?? 0, 0)} kt`],
    ['Runway available', L.asked.includes('takeoff') ? `${whole(L.runway_length_available_ft)} ft` : 'not given'],
    ['Landing distance available', L.asked.includes('landing') ? `${whole(L.landing_distance_available_ft)} ft` : 'not given'],
    ['Takeoff rules', rulesText(s.base.takeoff_rules, [['vmcg_kt', 'VMCG', ' kt'], ['vmca_kt', 'VMCA', ' kt'], ['flap_deg', 'flap', '°']])],
    ['Landing rules', rulesText(s.base.landing_rules, [['flap_deg', 'flap', '°'], ['max_sink_rate_fps', 'max sink', ' ft/s']])],
  ], 'told'));
  return b;
}

function failed(b, phase, status) {
  const p = el('p', 'told-failed', `NO VALID ${phase.toUpperCase()}: ${WHY[status] || `the run ended "${status.replaceAll('_', ' ')}"`}`);
  p.dataset.testid = `told-${phase}-failed`;
  b.append(p);
  return b;
}

// A phase's block: its speeds, large, then its distance against what is
// available and its weight against the field limit; or why it has none.
function phaseBlock(s, phase, speeds, rows) {
  const r = s[phase];
  const b = block(phase === 'takeoff' ? 'Takeoff' : 'Landing', `told-${phase}`);
  if (!r || !r.ok) return failed(b, phase, r ? r.status : 'not_run');
  const fits = (x) => x && (x.fits ? 'good' : 'bad');
  const m = marginText(r.field, r.available);
  const w = limitText(s.weight, r.limit);
  // A limit asked for but not answered says so; one not asked says why not.
  const limit = w?.text ?? (Number.isFinite(r.available) ? 'no answer: see the problem above' : undefined);
  b.append(pairs(speeds(r), 'told'), pairs(rows(r, [m ? m.text : needed(r.field), fits(m)], [limit, fits(w)]), 'told'));
  return b;
}

const takeoffBlock = (s) => phaseBlock(s, 'takeoff',
  (t) => [['V1', knots(t.v1), 'v1'], ['VR', knots(t.vr), 'vr'], ['VLOF', knots(t.vlof), 'vlof']],
  (t, [field, fieldState], [limit, limitState]) => [
    ['Balanced field length', field, 'field', fieldState],
    ['Continued / aborted', `${needed(t.continued)} / ${needed(t.aborted)}`],
    ['Engine-out climb at liftoff', `${fmt(t.climb, 0)} ft/min`, 'climb', t.climb < 0 ? 'bad' : ''],
    ['Field-limited takeoff weight', limit ?? 'not asked (no runway length given)', 'limit', limitState],
  ]);

const landingBlock = (s) => phaseBlock(s, 'landing',
  (l) => [['Approach', knots(l.approach), 'approach'], ['Glide slope', `${fmt(l.glide, 1)}°`]],
  (l, [field, fieldState], [limit, limitState]) => [
    [`Total distance over ${fmt(l.obstacle ?? 50, 0)} ft`, field, 'landing-field', fieldState],
    ['Field-limited landing weight', limit ?? 'not asked (no landing distance given)', 'landing-limit', limitState],
  ]);

// Sentences for the program's warnings the crew must read; the rest keep the program's text.
const WARNING_WORDS = {
  TAILWIND: 'A tailwind: the distances are for it, with no factor on it.',
  V1_BELOW_VMCG: 'V1 fell below VMCG and was raised to it.',
  FIELD_NOT_BALANCED: 'The continued and aborted distances do not balance.',
  THROTTLE_ABOVE_MAX: 'The approach needs more than maximum thrust.',
  THROTTLE_BELOW_IDLE: 'The approach needs less than idle thrust.',
};

const sentence = (text) => text.charAt(0).toUpperCase() + text.slice(1).toLowerCase();

// Every warning in words: the engine-out climb, distances over what is available, weights over the limits, the program's own.
export function warningsOf(s) {
  const out = [];
  const t = s.takeoff, l = s.landing;
  if (t?.ok) {
    if (t.climb < 0) out.push(`No engine-out climb at liftoff: with an engine failed the aircraft descends at ${whole(-t.climb)} ft/min.`);
    else if (Number.isFinite(t.minClimb) && t.climb < t.minClimb) out.push(`Engine-out climb at liftoff ${whole(t.climb)} ft/min is below the ${whole(t.minClimb)} ft/min asked.`);
    const m = marginText(t.field, t.available);
    if (m && !m.fits) out.push(`The balanced field length is longer than the runway available by ${whole(Math.ceil(-m.margin))} ft.`);
    const w = limitText(s.weight, t.limit);
    if (w && !w.fits) out.push(`Takeoff weight: ${w.text}.`);
  }
  if (l?.ok) {
    const m = marginText(l.field, l.available);
    if (m && !m.fits) out.push(`The landing distance is longer than the distance available by ${whole(Math.ceil(-m.margin))} ft.`);
    const w = limitText(s.weight, l.limit);
    if (w && !w.fits) out.push(`Landing weight: ${w.text}.`);
  }
  for (const [phase, r] of [['Takeoff', t], ['Landing', l]])
    for (const w of r?.warnings || []) if (w.severity !== 'info') out.push(`${phase}: ${WARNING_WORDS[w.code] || `${sentence(w.message)}.`}`);
  return out;
}

function warningsBlock(s) {
  const b = block('Warnings', 'told-warnings');
  const list = warningsOf(s);
  const ul = el('ul', 'told-warning-list');
  for (const w of list.length ? list : ['None.']) ul.append(el('li', list.length ? 'bad' : '', w));
  b.append(ul);
  return b;
}

const BLOCKS = [inputsBlock, takeoffBlock, landingBlock, warningsBlock];

// Fills the card from a run's outcome ({base, takeoff, landing, limits, accuracy, link}).
export function renderTold(outcome) {
  const s = summarize(outcome);
  const when = new Date().toISOString().replace('T', ' ').slice(0, 16);
  const meta = el('p', 'told-meta', `Computed ${when} UTC by MILSTOL (${outcome.accuracy}). Speeds to the nearest knot; distances needed rounded up, margins and weight limits down. For planning: check against the flight manual.`);
  const link = el('p', 'told-link');
  link.append('Link to this case: ', Object.assign(el('a', '', outcome.link), { href: outcome.link }));
  $('told-body').replaceChildren(...BLOCKS.map((make) => make(s)), meta, link);
  setToldState(s.takeoff?.ok && s.landing?.ok ? 'current' : 'failed');
  return s;
}

const STATE_WORDS = {
  empty: 'no case run yet', running: 'computing…', current: 'for the inputs shown', failed: 'for the inputs shown: no valid answer for a phase',
  stale: 'STALE: the inputs changed after this card was computed', refused: 'not computed: fix the inputs named above',
};

export function setToldState(state) {
  $('told').dataset.state = state;
  $('told-state').textContent = STATE_WORDS[state];
  $('print').disabled = !['current', 'failed', 'stale'].includes(state);
  $('pin').disabled = !['current', 'failed'].includes(state);
}

export function clearTold(state, text) {
  $('told-body').replaceChildren(el('p', 'note', text));
  setToldState(state);
}
