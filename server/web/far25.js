// The far-25 figures (result.far25, under `"standard": "far-25"`): on the
// takeoff and landing cards, and as the TOLD card's civil blocks. Each is a
// distance against its declared distance with the margin, or a speed or a
// gradient against its minimum, in words. Distances are rounded up to the
// foot and margins down, as on the card; on the result cards they are shown
// in the length unit chosen (rounded in it), on the TOLD card in ft. A run
// that ends without an answer shows every figure as a dash.
import { $ } from './dom.js';
import { fmt, kt } from './format.js';
import { STATUS_OK, whyText } from './results.js';
import { pairs, block, row, knots, needed, marginText, failedLine, FEET } from './told-parts.js';
import { lengthUnit } from './units.js';

const BOUND_WORDS = { vmcg: ', held at VMCG', vr: ', held at VR' };
const SET_BY = { vmcg: 'VMCG', vr: 'VR', takeoff_distance: 'TODA', accelerate_stop_distance: 'ASDA', takeoff_run: 'TORA' };
const setBy = (s) => SET_BY[s] || String(s || '').replaceAll('_', ' ');

// A required distance against a declared one (its margin), or alone when none is declared: [text, state].
function against(required, check, name, unit) {
  const m = marginText(required, check?.available_ft, name, unit);
  return m ? [m.text, m.fits ? 'good' : 'bad'] : [needed(required, unit)];
}

// A speed against its stall and control margins, in words: [text, state].
function speedCheck(c, speed) {
  if (!c) return ['—'];
  const ok = c.meets_stall_margin && c.meets_vmc_margin;
  const vmc = c.vmc_kt > 0 ? ` and ${fmt(c.vmc_margin, 2)} × VMCA ${kt(c.vmc_kt)} kt` : '';
  return [`${speed(c.speed_kt)}: ${ok ? 'meets' : 'below'} its minimum ${speed(c.minimum_kt)} ` +
    `(${fmt(c.stall_margin, 2)} × VSR ${kt(c.reference_stall_speed_kt)} kt${vmc}); reported, not enforced`, ok ? 'good' : 'bad'];
}

const exact = (v) => `${kt(v)} kt`;

// The takeoff's figures: [label, text, testid, state].
export function far25TakeoffRows(f, speed = exact, unit = FEET) {
  const c = f.declared_distance_checks || {};
  const range = f.v1_range;
  const seg = f.second_segment || {};
  return [
    row('V1', 'v1', [`${speed(f.v1_kt)} (${f.v1_choice}${BOUND_WORDS[f.v1_bound] || ''})`]),
    ...(range ? [row('V1 range', 'v1-range', range.exists
      ? [`${speed(range.lowest_kt)} (${setBy(range.lowest_set_by)}) to ${speed(range.highest_kt)} (${setBy(range.highest_set_by)})`]
      : ['none: no V1 fits every declared distance', 'bad'])] : []),
    row('Takeoff distance (TOD)', 'tod', against(f.takeoff_distance?.distance_ft, c.takeoff_distance_available, 'TODA', unit)),
    row('Accelerate-stop (ASD)', 'asd', against(f.accelerate_stop?.distance_ft, c.accelerate_stop_distance_available, 'ASDA', unit)),
    row('Takeoff run (TOR)', 'tor', against(f.takeoff_run?.distance_ft, c.takeoff_run_available, 'TORA', unit)),
    row('Second segment', 'second-segment', [`${fmt(seg.gradient_percent, 2)} % of ${fmt(seg.required_percent, 1)} % required`, seg.meets ? 'good' : 'bad']),
    row('V2', 'v2', speedCheck(f.v2, speed)),
  ];
}

// The landing's figures: [label, text, testid, state].
export function far25LandingRows(f, speed = exact, unit = FEET) {
  return [
    row('Landing distance, screen to rest', 'landing-distance', [needed(f.landing_distance_ft, unit)]),
    row('Operating factor', 'operating-factor', [`× ${fmt(f.operating_factor, 3)}`]),
    row('Required landing distance', 'required-landing', against(f.required_landing_distance_ft, f.landing_distance_available, 'LDA', unit)),
    row('VREF', 'vref', speedCheck(f.vref, speed)),
  ];
}

const ROWS = { takeoff: far25TakeoffRows, landing: far25LandingRows };

// The far-25 section of a phase's card: its figures, or dashes and why when the run has no answer.
export function renderFar25(phase, r) {
  const box = $(`${phase}-far25`);
  const f = r?.far25;
  box.hidden = !f;
  if (!f) return box.replaceChildren();
  const ok = STATUS_OK.has(r.status);
  const list = ROWS[phase](f, exact, lengthUnit()).map(([label, text, testid, state]) => [label, ok ? text : '—', testid, ok ? state : '']);
  const head = document.createElement('h3');
  head.textContent = `far-25 (14 CFR Part 25${phase === 'landing' ? ', 121.195 factors' : ''})`;
  box.replaceChildren(head, pairs(list, 'far25'));
  if (!ok) {
    const why = document.createElement('p');
    why.className = 'why';
    why.textContent = `No far-25 ${phase}: ${whyText(r.status)}`;
    box.append(why);
  }
}

// The speeds the card shows large, above its lines.
const BIG = {
  takeoff: (f) => [['V1', knots(f.v1_kt), 'big-v1'], ['V2', knots(f.v2?.speed_kt), 'big-v2']],
  landing: (f) => [['VREF', knots(f.vref?.speed_kt), 'big-vref']],
};

// The TOLD card's civil block of a phase, whole knots; or why it has none.
export function far25Block(phase, r, extra = []) {
  const b = block(`${phase === 'takeoff' ? 'Takeoff' : 'Landing'}, far-25 (civil)`, `told-${phase}`);
  b.classList.add('told-far25');
  if (r.ok) b.append(pairs(BIG[phase](r.far25), 'told-far25'), pairs([...ROWS[phase](r.far25, knots), ...extra], 'told-far25'));
  else b.append(failedLine(phase, whyText(r.status)));
  return b;
}
