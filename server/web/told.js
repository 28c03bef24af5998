// The TOLD card: one case's takeoff and landing data on one printable page,
// built from blocks: the case, the takeoff, the landing, the warnings. The
// takeoff and landing are the server's TOLD card (POST /v1/told) on a runway
// that declares TORA under the military rules; the civil far-25 figures
// under far-25; else the 1973 run's own figures.
import { $ } from './dom.js';
import { fmt } from './format.js';
import { ATMOSPHERES } from './fields.js';
import { STATUS_OK, whyText } from './results.js';
import { quantityText } from './units.js';
import { declaredText, windWords } from './runway-report.js';
import { far25Block } from './far25.js';
import { militaryTakeoffBlock, militaryLandingBlock } from './told-military.js';
import { el, pairs, block, whole, knots, needed, down, marginText, failedLine } from './told-parts.js';

const length = (v) => quantityText('length', v);

function dayName(a) {
  if (!a) return '';
  if (a.day === 'temperature') return quantityText('temperature', a.temperature_F);
  return (ATMOSPHERES.find(([d]) => d === a.day) || [, a.day])[1];
}

// What a case's figures are, in numbers and words: the card and the comparison read the same summary.
export function summarize(outcome) {
  const { base } = outcome;
  const L = base.limits;
  const t = outcome.takeoff?.result;
  const l = outcome.landing?.result;
  const limit = (phase) => outcome.limits?.[phase]?.weight_limit ?? null;
  return {
    base,
    weight: base.conditions.weight_lb,
    takeoff: t ? {
      ok: STATUS_OK.has(t.status), status: t.status,
      v1: t.v1_kt, vr: t.vr_kt, vlof: t.vlof_kt,
      field: t.balanced_field_length_ft, continued: t.continued_distance_ft, aborted: t.aborted_distance_ft,
      available: L.asked.includes('takeoff') ? L.runway_length_available_ft : undefined, availableName: L.declared.takeoff ? 'TORA' : 'available',
      climb: t.liftoff?.climb_rate_available_fpm, minClimb: L.min_climb_rate_fpm,
      limit: limit('takeoff'), warnings: t.warnings || [], far25: t.far25, runway: t.runway,
    } : null,
    landing: l ? {
      ok: STATUS_OK.has(l.status), status: l.status,
      approach: l.approach_speed_kt, glide: l.glide_slope_deg, field: l.total_distance_ft,
      available: L.asked.includes('landing') ? L.landing_distance_available_ft : undefined, availableName: L.declared.landing ? 'LDA' : 'available',
      obstacle: outcome.landing.rules?.obstacle_height_ft,
      limit: limit('landing'), warnings: l.warnings || [], far25: l.far25,
    } : null,
    told: outcome.told?.card ?? null,
    toldLimit: outcome.toldLimit?.weight_limit ?? null,
  };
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

const fits = (x) => x && (x.fits ? 'good' : 'bad');

// A weight limit's pair: asked and answered, asked and not answered, or not asked.
function limitPair(label, testid, weight, w, asked, notAsked) {
  const text = limitText(weight, w);
  return [label, text?.text ?? (asked ? 'no answer: see the problem above' : notAsked), testid, fits(text)];
}

function rulesText(rules, names) {
  return names.filter(([k]) => rules[k] !== undefined).map(([k, label, unit]) => `${label} ${fmt(rules[k], 0)}${unit}`).join(', ') || 'listing defaults';
}

// The altitude as given: the pressure altitude, or the field elevation with its altimeter and the pressure altitude it gives.
function altitudeText(c, report) {
  if (!c.field) return length(c.runway_altitude_ft ?? 0);
  const pressure = Number.isFinite(report?.pressure_altitude_ft) ? `: pressure altitude ${length(report.pressure_altitude_ft)}` : '';
  return `field ${length(c.field.elevation_ft)}, QNH ${quantityText('pressure', c.field.altimeter_setting, 2)}${pressure}`;
}

function windText(c, report) {
  if (!c.wind) return `headwind ${fmt(c.headwind_kt ?? 0, 0)} kt`;
  const gust = c.wind.gust_kt != null ? ` gusting ${fmt(c.wind.gust_kt, 0)}` : '';
  const w = report?.wind ? windWords(report.wind) : null;
  return `from ${fmt(c.wind.from_deg, 0)}° at ${fmt(c.wind.speed_kt, 0)}${gust} kt, runway ${fmt(c.runway?.heading_deg, 0)}°${w ? `: ${w.head}, ${w.cross}` : ''}`;
}

const SURFACE_TEXT = { condition: (v) => v, rcr: (v) => `RCR ${v}`, rcam: (v) => `RCAM ${v}`, braking_friction: (v) => `braking friction ${v}` };

function runwayText(c, report) {
  const r = c.runway || {};
  const declared = declaredText(report?.declared_distances) || declaredText(r.distances);
  const surface = Object.entries(r.surface || {}).map(([k, v]) => SURFACE_TEXT[k](v)).join(', ');
  return [declared, r.slope_percent ? `slope ${r.slope_percent > 0 ? '+' : ''}${fmt(r.slope_percent, 1)} %` : '', surface].filter(Boolean).join('; ');
}

function inputsBlock(s) {
  const b = block('Case', 'told-inputs');
  const c = s.base.conditions;
  const L = s.base.limits;
  const report = s.takeoff?.runway;
  const aircraft = $('aircraft').selectedOptions[0]?.textContent || s.base.aircraft_id;
  const landing = s.base.landing_aircraft_id !== s.base.aircraft_id ? ($('landing-aircraft').selectedOptions[0]?.textContent || s.base.landing_aircraft_id) : null;
  const runway = runwayText(c, report);
  const available = (phase, key) => (L.asked.includes(phase) && !L.declared[phase] ? length(L[key]) : null);
  b.append(pairs([
    ['Aircraft', landing ? `${aircraft}; landing: ${landing}` : aircraft],
    ['Gross weight', `${whole(c.weight_lb)} lb`, 'weight'],
    ['Runway altitude', altitudeText(c, report), 'altitude'],
    ['Atmosphere', dayName(c.atmosphere)],
    ['Wind', windText(c, report), 'wind'],
    ...(runway ? [['Runway', runway, 'runway']] : []),
    ['Runway available', available('takeoff', 'runway_length_available_ft') ?? (L.declared.takeoff ? 'the TORA' : 'not given')],
    ['Landing distance available', available('landing', 'landing_distance_available_ft') ?? (L.declared.landing ? 'the LDA' : 'not given')],
    ['Rule set', s.base.takeoff_rules.standard ?? 'milstol-1973'],
    ['Takeoff rules', rulesText(s.base.takeoff_rules, [['vmcg_kt', 'VMCG', ' kt'], ['vmca_kt', 'VMCA', ' kt'], ['flap_deg', 'flap', '°']])],
    ['Landing rules', rulesText(s.base.landing_rules, [['flap_deg', 'flap', '°'], ['max_sink_rate_fps', 'max sink', ' ft/s']])],
  ], 'told'));
  return b;
}

// A phase's block from the 1973 run: its speeds, large, then its distance
// against what is available and its weight against the field limit; or why it has none.
function phaseBlock(s, phase, speeds, rows) {
  const r = s[phase];
  const b = block(phase === 'takeoff' ? 'Takeoff' : 'Landing', `told-${phase}`);
  if (!r || !r.ok) {
    b.append(failedLine(phase, whyText(r ? r.status : 'not_run')));
    return b;
  }
  const m = marginText(r.field, r.available, r.availableName);
  b.append(pairs(speeds(r), 'told'), pairs(rows(r, [m ? m.text : needed(r.field), fits(m)]), 'told'));
  return b;
}

const climbPair = (t) => ['Engine-out climb at liftoff', `${fmt(t.climb, 0)} ft/min`, 'climb', t.climb < 0 ? 'bad' : ''];
const takeoffLimitPair = (s) => limitPair('Field-limited takeoff weight', 'limit', s.weight, s.takeoff.limit, Number.isFinite(s.takeoff.available), 'not asked (no runway length given)');
const landingLimitPair = (s) => limitPair('Field-limited landing weight', 'landing-limit', s.weight, s.landing.limit, Number.isFinite(s.landing.available), 'not asked (no landing distance given)');

function takeoffBlock(s) {
  if (s.told) {
    const asked = s.base.limits.asked.includes('takeoff');
    return militaryTakeoffBlock(s.told, limitPair('Field-limited weight (an S1 exists)', 's1-limit', s.weight, s.toldLimit, asked, 'not asked'));
  }
  if (s.takeoff?.far25) return far25Block('takeoff', s.takeoff, s.takeoff.ok ? [climbPair(s.takeoff), takeoffLimitPair(s)] : []);
  return phaseBlock(s, 'takeoff',
    (t) => [['V1', knots(t.v1), 'v1'], ['VR', knots(t.vr), 'vr'], ['VLOF', knots(t.vlof), 'vlof']],
    (t, [field, fieldState]) => [
      ['Balanced field length', field, 'field', fieldState],
      ['Continued / aborted', `${needed(t.continued)} / ${needed(t.aborted)}`],
      climbPair(t),
      takeoffLimitPair(s),
    ]);
}

function landingBlock(s) {
  if (s.told?.landing) return militaryLandingBlock(s.told.landing, s.landing ? landingLimitPair(s) : null);
  if (s.landing?.far25) return far25Block('landing', s.landing, s.landing.ok ? [landingLimitPair(s)] : []);
  return phaseBlock(s, 'landing',
    (l) => [['Approach', knots(l.approach), 'approach'], ['Glide slope', `${fmt(l.glide, 1)}°`]],
    (l, [field, fieldState]) => [
      [`Total distance over ${fmt(l.obstacle ?? 50, 0)} ft`, field, 'landing-field', fieldState],
      landingLimitPair(s),
    ]);
}

// Sentences for the program's warnings the crew must read; the rest keep the program's text.
const WARNING_WORDS = {
  TAILWIND: 'A tailwind: the distances are for it, with no factor on it.',
  V1_BELOW_VMCG: 'V1 fell below VMCG and was raised to it.',
  FIELD_NOT_BALANCED: 'The continued and aborted distances do not balance.',
  THROTTLE_ABOVE_MAX: 'The approach needs more than maximum thrust.',
  THROTTLE_BELOW_IDLE: 'The approach needs less than idle thrust.',
  SCREEN_NOT_REACHED: 'With an engine out the climb does not reach the screen height.',
};

const sentence = (text) => text.charAt(0).toUpperCase() + text.slice(1).toLowerCase();
const programWarnings = (who, list) => (list || []).filter((w) => w.severity !== 'info').map((w) => `${who}: ${WARNING_WORDS[w.code] || `${sentence(w.message)}.`}`);

// The far-25 checks that fail, in words.
function far25Warnings(t, l) {
  const out = [];
  if (t?.ok && t.far25) {
    if (t.far25.fits_declared_distances === false && t.far25.declared_distance_checks) out.push('far-25: the takeoff does not fit every declared distance at its V1.');
    if (t.far25.second_segment && !t.far25.second_segment.meets) out.push('far-25: the second-segment climb gradient is below the minimum.');
  }
  if (l?.ok && l.far25?.landing_distance_available && !l.far25.landing_distance_available.fits) out.push('far-25: the required landing distance is longer than the LDA.');
  return out;
}

// Every warning in words: the engine-out climb, distances over what is available, weights over the limits, the TOLD card's, the program's own.
export function warningsOf(s) {
  const out = [];
  const t = s.takeoff, l = s.landing;
  if (s.told?.status === 'no_decision_speed') out.push(`NO DECISION SPEED (S1): short by ${fmt(s.told.takeoff.decision.shortfall_kt, 1)} kt; the takeoff block says why.`);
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
  out.push(...far25Warnings(t, l), ...programWarnings('TOLD card', s.told?.warnings), ...programWarnings('Takeoff', t?.warnings), ...programWarnings('Landing', l?.warnings));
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

// Fills the card from a run's outcome ({base, takeoff, landing, limits, told, toldLimit, accuracy, link, when}).
export function renderTold(outcome) {
  const s = summarize(outcome);
  const kind = s.told ? 'the server\'s TOLD card (military rules): its speeds and distances as the server rounds them, limit speeds to their safe side'
    : 'speeds to the nearest knot; distances needed rounded up, margins and weight limits down';
  const meta = el('p', 'told-meta', `Computed ${outcome.when} UTC by MILSTOL (${outcome.accuracy}): ${kind}. Speeds are true airspeeds. For planning: check against the flight manual.`);
  const link = el('p', 'told-link');
  link.append('Link to this case: ', Object.assign(el('a', '', outcome.link), { href: outcome.link }));
  $('told-body').replaceChildren(...BLOCKS.map((make) => make(s)), meta, link);
  $('told').dataset.card = s.told ? 'military' : s.takeoff?.far25 ? 'far-25' : '1973';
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
