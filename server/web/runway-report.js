// What the runway and the weather came to for a run (result.runway): the
// pressure altitude and temperature used, the wind's head and cross
// components on the runway and the wind the run used along it, the braking
// and what set it, and the declared distances. Shown in the units chosen.
import { $ } from './dom.js';
import { fmt } from './format.js';
import { quantityText } from './units.js';

const knots = (v) => `${fmt(Math.abs(v), 1)} kt`;
const length = (v) => quantityText('length', v);

// "headwind 10.4 kt, crosswind 6.0 kt from the right": each component in words, with its test hook.
export function windWords(w) {
  const head = w.headwind_kt >= 0 ? `headwind ${knots(w.headwind_kt)}` : `tailwind ${knots(w.headwind_kt)}`;
  const side = w.crosswind_kt === 0 ? '' : w.crosswind_kt > 0 ? ' from the right' : ' from the left';
  const gust = Number.isFinite(w.gust_headwind_kt) ? `; in the gust ${knots(w.gust_headwind_kt)} along, ${knots(w.gust_crosswind_kt)} across` : '';
  return { head, cross: `crosswind ${knots(w.crosswind_kt)}${side}`, gust };
}

function span(text, testid) {
  const s = document.createElement('span');
  s.textContent = text;
  if (testid) s.dataset.testid = testid;
  return s;
}

// The declared distances in one line: "TORA 3,500 ft, TODA 3,800 ft, ASDA 3,700 ft, LDA 3,000 ft".
export function declaredText(d) {
  if (!d) return '';
  return [['TORA', d.takeoff_run_available_ft], ['TODA', d.takeoff_distance_available_ft], ['ASDA', d.accelerate_stop_distance_available_ft],
    ['LDA', d.landing_distance_available_ft]].filter(([, v]) => Number.isFinite(v)).map(([n, v]) => `${n} ${length(v)}`).join(', ');
}

export function clearRunwayReport(phase) {
  const box = $(`${phase}-runway`);
  box.hidden = true;
  box.replaceChildren();
}

// `resp` is the phase's answer: its echoed conditions say what was asked, result.runway what it came to.
export function renderRunwayReport(phase, resp) {
  const box = $(`${phase}-runway`);
  const r = resp?.result?.runway;
  if (!r) return clearRunwayReport(phase);
  const c = resp.conditions || {};
  const parts = [span(`Runway: pressure altitude ${length(r.pressure_altitude_ft)}, ${quantityText('temperature', r.temperature_F)}; ` +
    `slope ${r.slope_percent > 0 ? '+' : ''}${fmt(r.slope_percent, 1)} %; braking ${fmt(r.braking_friction, 2)} (${r.braking_source}${r.wet_braking_curve ? ', falling with speed' : ''}), ${r.wet ? 'wet' : 'dry'}.`)];
  if (r.wind && c.wind) {
    const w = windWords(r.wind);
    const gust = c.wind.gust_kt != null ? ` gusting ${fmt(c.wind.gust_kt, 0)}` : '';
    parts.push(span(` Wind from ${fmt(c.wind.from_deg, 0)}° at ${fmt(c.wind.speed_kt, 0)}${gust} kt on runway ${fmt(c.runway?.heading_deg, 0)}°: `),
      span(w.head, `${phase}-headwind`), span(', '), span(w.cross, `${phase}-crosswind`), span(`${w.gust}.`));
    if (Number.isFinite(r.crosswind_limit_kt))
      parts.push(span(` ${r.crosswind_within_limit ? 'Within' : 'BEYOND'} the aircraft's ${fmt(r.crosswind_limit_kt, 0)} kt crosswind limit.`));
  }
  parts.push(span(` Wind used along the runway: ${r.headwind_used_kt < 0 ? 'tailwind' : 'headwind'} ${knots(r.headwind_used_kt)}${r.headwind_is_true ? ' true' : ' equivalent'}.`));
  const declared = declaredText(r.declared_distances);
  if (declared) parts.push(span(` Declared: ${declared}.`));
  box.replaceChildren(...parts);
  box.hidden = false;
}
