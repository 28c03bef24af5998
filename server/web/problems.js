// Showing problem+json answers and local complaints in words, marking the
// input they name; the server's own text stays under "Technical details".
import { $ } from './dom.js';
import { RULES } from './fields.js';
import { rangeText } from './checks.js';
import { markInput } from './typing.js';

// Where a pointer into the conditions' site (or a chart's runway and wind) lands: ['wind', 'gust_kt'] -> c-wind_gust_kt.
function siteInput([group, name, sub]) {
  if (group === 'field') return name === 'elevation_ft' ? 'c-field_elevation_ft' : 'c-altimeter_setting';
  if (group === 'wind') return `c-wind_${name}`;
  if (name === 'heading_deg') return 'c-heading_deg';
  if (name === 'surface') return !sub || sub === 'condition' ? 'r-surface' : `r-${sub}`;
  if (name === 'distances') return `r-${sub || 'takeoff_run_available_ft'}`;
  return `r-${name}`;
}
const SITE = new Set(['field', 'wind', 'runway']);

// Where a problem's JSON pointer lands on the form, per request kind.
function inputForPointer(kind, pointer) {
  if (kind === 'aircraft-upload') return 'aircraft-file';
  if (kind === 'deck') return 'deck-file';
  if (!pointer) return null;
  const path = pointer.split('/').slice(1);
  const [a, b, c] = path;
  if (a === 'conditions' && SITE.has(b)) return siteInput(path.slice(1));
  if (SITE.has(a)) return siteInput(path);
  if (a === 'aircraft_id' || a === 'aircraft') return kind.startsWith('landing') && $('landing-aircraft').value ? 'landing-aircraft' : 'aircraft';
  if (a === 'conditions') {
    if (b === 'atmosphere') return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
    return $(`c-${b}`) ? `c-${b}` : null;
  }
  if (b === 'standard' && /rules$/.test(a)) return 'rules-standard';
  if (a === 'rules') return kind.startsWith('takeoff') ? `t-${b}` : `l-${b}`;
  if (a === 'takeoff_rules') return `t-${b}`;
  if (a === 'landing_rules') return `l-${b}`;
  if (a === 'accuracy') return b === 'tolerance' ? 'a-tolerance' : 'a-mode';
  if (a === 'weights_lb') return 's-weight_from';
  if (a === 'runway_altitudes_ft') return 's-altitudes';
  if (a === 'headwinds_kt' || a === 'headwind_kt') return 'c-headwind_kt';
  if (a === 'atmospheres') {
    if ($('s-atmospheres').value.trim()) return 's-atmospheres';
    return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
  }
  return $(`w-${a}`) ? `w-${a}` : null;
}

const KIND_NAMES = {
  takeoff: 'Takeoff', landing: 'Landing', matrix: 'Weight sweep', charts: 'Charts', 'charts-csv': 'CSV download',
  'takeoff-weight-limit': 'Takeoff weight limit', 'landing-weight-limit': 'Landing weight limit',
  'takeoff-sensitivities': 'Takeoff sensitivities', 'landing-sensitivities': 'Landing sensitivities',
  'aircraft-upload': 'Aircraft upload', deck: 'Deck', aircraft: 'Aircraft list', input: 'Input', scenario: 'Link',
  told: 'TOLD card', 'told-weight-limit': 'TOLD weight limit',
};

// An input's name as the form shows it, with its unit: "Runway length available (ft)".
export function fieldName(inputId) {
  const label = document.querySelector(`label[for="${inputId}"]`);
  return label?.dataset.fieldName || label?.textContent.trim() || inputId;
}

// The server's rule text in words: "> 0 and at most 5000000" -> "more than 0 and at most 5000000".
const inWords = (text) => text.replace(/>=\s?/g, 'at least ').replace(/<=\s?/g, 'at most ').replace(/>\s?/g, 'more than ').replace(/<\s?/g, 'less than ');

// What went wrong, for the person at the page: [short head, a sentence].
function explain(kind, problem, inputId) {
  const type = (problem.type || '').replace('urn:milstol:problem:', '');
  const field = inputId ? fieldName(inputId) : '';
  const own = problem.pointer && problem.detail?.startsWith(`${problem.pointer}: `) ? problem.detail.slice(problem.pointer.length + 2) : problem.detail || '';
  if (problem.local) return [`check ${field}`, `${field} ${problem.detail}.`];
  if (kind === 'aircraft-upload') {
    if (type === 'malformed-json') return ['the file is not JSON', `The aircraft definition file is not valid JSON (${problem.detail}). Upload a definition in the form of docs/examples/sample-aircraft.json.`];
    if (problem.pointer) return ['the definition breaks a rule', `In the aircraft definition file, ${problem.pointer.slice(1).replaceAll('/', ' → ')} ${inWords(own)}.`];
    return [problem.title || 'refused', `The aircraft definition file was refused: ${problem.detail || problem.title}.`];
  }
  if (kind === 'deck') return ['the deck could not be read', `The deck file could not be read: ${problem.detail || problem.title}.`];
  if (type === 'unknown-aircraft') return ['aircraft not stored', 'The chosen aircraft is not stored on this server (it restarted, or its store dropped it): upload its definition or deck again, or choose another aircraft.'];
  if (!problem.status) return ['no answer', `The server could not be reached (${problem.detail || 'no answer'}): check the connection and run again.`];
  if (problem.status === 503 || problem.status === 408 || type === 'overloaded' || type === 'request-timeout')
    return ['the server is busy', 'The server is busy or the request took too long: run again in a moment.'];
  if (field && type === 'invalid-field') {
    const rule = RULES[inputId];
    const range = rule && rangeText(rule);
    return [`check ${field}`, range && /must be/.test(own) ? `${field} must be ${range}.` : `${field} ${inWords(own)}.`];
  }
  if (field) return [`check ${field}`, `${field}: ${inWords(own)}.`];
  return [problem.title || 'the request failed', `${problem.title || 'The request failed'}${own ? `: ${inWords(own)}` : ''}.`];
}

export function clearProblems() {
  $('problems').replaceChildren();
  for (const e of document.querySelectorAll('.invalid')) markInput(e.id, '');
}

function namesOf(kinds) {
  return kinds.split(' ').map((k, i) => (i ? (KIND_NAMES[k] || k).toLowerCase() : KIND_NAMES[k] || k)).join(' and ');
}

// Shows a problem+json body (or a local complaint, with `local` and `inputId`) and marks the input it names.
export function showProblem(kind, problem) {
  const inputId = problem.inputId || inputForPointer(kind, problem.pointer);
  const input = inputId && $(inputId) ? $(inputId) : null;
  const [head, words] = explain(kind, problem, input ? inputId : null);
  const signature = JSON.stringify([problem.status, problem.title, problem.detail, problem.pointer, problem.line]);
  const same = [...$('problems').children].find((b) => b.dataset.signature === signature);
  if (same) {
    // The same complaint about the same input from another request: say so once.
    same.dataset.kinds += ` ${kind}`;
    same.querySelector('.problem-head').textContent = `${namesOf(same.dataset.kinds)}: ${head}`;
    return;
  }
  const box = document.createElement('div');
  Object.assign(box.dataset, { signature, kinds: kind, kind, testid: 'problem' });
  box.className = 'problem';
  box.setAttribute('role', 'alert');
  const top = document.createElement('div');
  top.className = 'problem-head';
  top.textContent = `${KIND_NAMES[kind] || kind}: ${head}`;
  const text = document.createElement('p');
  text.className = 'problem-words';
  text.dataset.testid = 'problem-words';
  text.textContent = words;
  box.append(top, text);
  if (!problem.local) box.append(technical(problem));
  $('problems').append(box);
  if ($('problems').children.length === 1) $('problems').scrollIntoView({ block: 'nearest' }); // wherever the page was scrolled to
  if (input) {
    markInput(inputId, words);
    input.dataset.problemPointer = problem.pointer || '';
    const details = input.closest('details');
    if (details) details.open = true;
  }
}

// The server's answer as it came, folded away: for a bug report, not for reading.
function technical(problem) {
  const more = document.createElement('details');
  more.className = 'problem-tech';
  const summary = document.createElement('summary');
  summary.textContent = 'Technical details';
  const detail = document.createElement('code');
  detail.className = 'problem-detail';
  detail.dataset.testid = 'problem-detail';
  detail.textContent = problem.detail || '';
  const meta = document.createElement('div');
  meta.className = 'problem-meta';
  meta.textContent = [problem.status && `HTTP ${problem.status}`, problem.title, problem.pointer && `pointer ${problem.pointer}`,
    problem.line && `deck line ${problem.line}`, problem.type].filter(Boolean).join(' · ');
  more.append(summary, detail, meta);
  return more;
}
