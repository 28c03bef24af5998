// The server's TOLD card (POST /v1/told, on a runway that declares TORA,
// under the military rules) as the printed card's takeoff and landing
// blocks. Its speeds and distances are printed as the server rounds them
// (`card_kt`, `card_ft`: limit speeds to their safe side, distances up to
// 10 ft); the page adds the words, the margins against the declared
// distances and the weight against the field limit.
import { fmt } from './format.js';
import { STATUS_OK, whyText } from './results.js';
import { pairs, block, row, whole, el, failedLine, marginWords } from './told-parts.js';

const kt = (s) => (s && Number.isFinite(s.card_kt) ? `${whole(s.card_kt)} kt` : '—');
const ft = (d) => (d && Number.isFinite(d.card_ft) ? `${whole(d.card_ft)} ft` : '—');

const SET_BY = {
  vmcg: 'VMCG', minimum_go_speed: 'the minimum go speed', refusal_speed: 'the refusal speed', rotation_speed: 'VR', brake_energy_speed: 'the brake energy speed',
};

// The card's distance against a declared one, from the card's own figure: ["2,410 ft of TORA 2,500 ft: 90 ft to spare", state].
function againstDeclared(distance, available, name) {
  if (!distance || !Number.isFinite(distance.card_ft) || !Number.isFinite(available)) return [ft(distance)];
  const margin = available - distance.card_ft;
  return [`${ft(distance)} of ${name} ${whole(available)} ft: ${marginWords(margin)}`, margin >= 0 ? 'good' : 'bad'];
}

// Why the card has no decision speed, in words.
function noDecisionWords(card) {
  const d = card.takeoff.decision;
  const short = `${fmt(d.shortfall_kt, 1)} kt`;
  if (d.status === 'no_go_speed')
    return `NO DECISION SPEED: with an engine failed at any speed up to VR the takeoff does not reach liftoff within the TORA ` +
      `(at least ${short} short). Lower the weight or use a longer runway.`;
  return `NO DECISION SPEED: the lowest engine-failure speed the aircraft can go from (${kt(d.lower)}, ${SET_BY[d.lower_set_by]}) is ${short} above ` +
    `the highest it can stop from (${kt(d.upper)}, ${SET_BY[d.upper_set_by]}): between them an engine failure leaves it able neither to stop ` +
    'within the ASDA nor to go within the TORA. Lower the weight or use a longer runway.';
}

function refusalText(r) {
  if (r.status === 'above_liftoff_speed') return `VLOF: ${kt(r.speed)}, stops from liftoff within ASDA ${whole(r.available_ft)} ft`;
  return `${kt(r.speed)}: the highest that stops within ASDA ${whole(r.available_ft)} ft`;
}

function minimumGoText(g) {
  const within = g.to_screen ? `the screen within TODA ${whole(g.available_ft)} ft` : `TORA ${whole(g.available_ft)} ft`;
  if (g.status === 'from_brake_release') return `ANY: the go fits ${within} with the engine failed at brake release`;
  if (!g.speed) return g.status === 'screen_not_reached' ? 'none: the engine-out climb does not reach the screen' : 'none up to VR';
  return `${kt(g.speed)}: the lowest that goes within ${within}`;
}

function brakeText(b) {
  if (b.status === 'not_given') return '— (no brake energy limit given)';
  const top = b.status === 'above_liftoff_speed' ? ', within the limit even from VLOF' : '';
  return `${kt(b.speed)}${top}: ${fmt(b.energy_per_brake_ft_lb, 0)} of ${fmt(b.limit_per_brake_ft_lb, 0)} ft-lb per brake`;
}

function climbText(c) {
  return [`${fmt(c.gradient_percent, 2)} %, ${fmt(c.climb_rate_fpm, 0)} ft/min${c.climbs ? '' : ': DOES NOT CLIMB'}`, c.climbs ? '' : 'bad'];
}

function tireText(tire) {
  if (!tire) return ['— (no tire speed limit given)'];
  return [`${fmt(tire.ground_speed_kt, 0)} kt ground speed of ${fmt(tire.limit_kt, 0)} kt limit`, tire.within ? 'good' : 'bad'];
}

// The card's status when it has no S1: why, in words.
function statusLine(card) {
  if (card.takeoff.decision.status === 'exists') return [];
  const p = el('p', 'told-failed', noDecisionWords(card));
  p.dataset.testid = 'told-no-decision';
  return [p];
}

// The takeoff block: S1, VR and VLOF large; then every line of the card and
// the weight against the TOLD field limit (the heaviest with an S1).
export function militaryTakeoffBlock(card, limitLine) {
  const b = block('Takeoff: TOLD, military rules', 'told-takeoff');
  b.classList.add('told-military');
  if (card.status === 'takeoff_not_solved' || card.status === 'deadline_exceeded') {
    b.append(failedLine('takeoff', card.status === 'deadline_exceeded' ? 'the server\'s compute deadline stopped the card before it finished.'
      : 'a run of the card failed (its warnings below say why); none of its figures is to be read.'));
    return b;
  }
  const t = card.takeoff;
  const d = t.decision;
  const ok = d.status === 'exists' ? 'good' : 'bad';
  const screen = `${fmt(t.screen_height_ft, 0)} ft`;
  const acc = t.acceleration_check;
  b.append(pairs([['S1', d.s1 ? kt(d.s1) : 'NONE', 's1', ok], ['VR', kt(t.rotation_speed), 'vr'], ['VLOF', kt(t.liftoff_speed), 'vlof']], 'told'),
    ...statusLine(card),
    pairs([
      row('S1 window', 's1-window', [d.s1 ? `${kt(d.lower)} to ${kt(d.upper)}: ${SET_BY[d.lower_set_by]} to ${SET_BY[d.upper_set_by]}`
        : `none: short by ${fmt(d.shortfall_kt, 1)} kt`, ok]),
      row('Refusal speed', 'refusal', [refusalText(t.refusal)]),
      row('Minimum go speed', 'minimum-go', [minimumGoText(t.minimum_go)]),
      row('Brake energy speed (VB)', 'vb', [brakeText(t.brake_energy)]),
      row('Critical field length', 'cfl', againstDeclared(t.critical_field_length, t.critical_field_length_check.available_ft, 'TORA')),
      row('Critical engine failure speed', 'cefs', [kt(t.critical_engine_failure_speed)]),
      row('VMCG / VMCA', 'vmc', [`${kt(t.vmcg).replace(' kt', '')} / ${kt(t.vmca)}`]),
      row(`Climb-out speed (all engines, ${screen})`, 'climb-out', [kt(t.climb_out_speed)]),
      row('Acceleration check', 'acceleration-check', [acc ? `${fmt(acc.speed_kt, 0)} kt at ${ft(acc.distance)}, ${fmt(acc.time_s, 1)} s` : '— (no S1)']),
      row('Engine-out climb at VLOF', 'engine-out-climb', climbText(t.engine_out_climb)),
      row(`All engines: ground run / to ${screen}`, 'all-engines', [`${ft(t.all_engines_ground_run)} / ${t.all_engines_to_screen ? ft(t.all_engines_to_screen) : '— (not reached)'}`]),
      row('Engine out at S1 to liftoff', 'engine-out-liftoff', [t.engine_out_to_liftoff ? ft(t.engine_out_to_liftoff) : '— (no S1)']),
      row(`Reference zero (${screen})`, 'reference-zero', [t.reference_zero ? ft(t.reference_zero) : '— (not reached, engine out at S1)']),
      row('Tire speed', 'tire', tireText(t.tire_speed)),
      ...(limitLine ? [limitLine] : []),
    ], 'told'));
  return b;
}

// The landing block from the card: approach large; the distances against LDA (TORA when none is declared).
export function militaryLandingBlock(l, limitLine) {
  const b = block('Landing: TOLD, military rules', 'told-landing');
  b.classList.add('told-military');
  if (!STATUS_OK.has(l.status)) {
    b.append(failedLine('landing', whyText(l.status)));
    return b;
  }
  const name = l.against_declared_lda ? 'LDA' : 'TORA';
  b.append(pairs([['Approach', kt(l.approach_speed), 'approach'], ['Touchdown', kt(l.touchdown_speed), 'touchdown']], 'told'),
    pairs([
      row('Air, from the obstacle / ground roll', 'landing-segments', [`${ft(l.air_distance)} / ${ft(l.ground_distance)}`]),
      row('Total distance', 'landing-field', againstDeclared(l.total_distance, l.total_check.available_ft, name)),
      row('Go-around, engine out', 'go-around', [`${fmt(l.go_around_climb_rate_obstacle_fpm, 0)} ft/min at the obstacle, ${fmt(l.go_around_climb_rate_touchdown_fpm, 0)} at touchdown`,
        l.go_around_climb_rate_obstacle_fpm < 0 ? 'bad' : '']),
      ...(limitLine ? [limitLine] : []),
    ], 'told'));
  return b;
}
