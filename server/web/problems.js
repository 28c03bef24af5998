// Showing problem+json answers and local complaints, and marking the input they name.
import { $ } from './dom.js';

// Where a problem's JSON pointer lands on the form, per request kind.
function inputForPointer(kind, pointer) {
  if (!pointer) return null;
  const parts = pointer.split('/').slice(1);
  const [a, b, c] = parts;
  if (a === 'aircraft_id' || a === 'aircraft') return kind === 'aircraft-upload' ? 'aircraft-file' : 'aircraft';
  if (kind === 'aircraft-upload') return 'aircraft-file';
  if (kind === 'deck') return 'deck-file';
  if (a === 'conditions') {
    if (b === 'atmosphere') return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
    return $(`c-${b}`) ? `c-${b}` : null;
  }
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
  'aircraft-upload': 'Aircraft upload', deck: 'Deck', aircraft: 'Aircraft list', input: 'Input',
};

// An input's label as the form shows it, with its unit: "Runway length available (ft)".
export function fieldName(inputId) {
  const label = document.querySelector(`label[for="${inputId}"]`);
  if (!label) return inputId;
  const unit = label.querySelector('.sr-only')?.textContent || '';
  return `${label.firstChild?.textContent?.trim() || inputId}${unit}`;
}

export function clearProblems() {
  $('problems').replaceChildren();
  for (const e of document.querySelectorAll('.invalid')) {
    e.classList.remove('invalid');
    e.removeAttribute('aria-invalid');
  }
  for (const e of document.querySelectorAll('.field-error')) e.textContent = '';
}

function openSection(input) {
  const details = input.closest('details');
  if (details) details.open = true;
}

// Shows a problem+json body (or a local complaint) verbatim, and marks the input it names.
export function showProblem(kind, problem) {
  const signature = JSON.stringify([problem.status, problem.title, problem.detail, problem.pointer, problem.line]);
  const same = [...$('problems').children].find((b) => b.dataset.signature === signature);
  if (same) {
    // The same complaint about the same input from another request: say so once.
    same.dataset.kinds += ` ${kind}`;
    const names = same.dataset.kinds.split(' ').map((k, i) => (i ? (KIND_NAMES[k] || k).toLowerCase() : KIND_NAMES[k] || k));
    same.querySelector('.problem-head').textContent = `${names.join(' and ')}: ${problem.status ? problem.status + ' ' : ''}${problem.title || 'request failed'}`;
    return;
  }
  const box = document.createElement('div');
  box.dataset.signature = signature;
  box.dataset.kinds = kind;
  box.className = 'problem';
  box.setAttribute('role', 'alert');
  box.dataset.testid = 'problem';
  box.dataset.kind = kind;
  const head = document.createElement('div');
  head.className = 'problem-head';
  const status = problem.status ? `${problem.status} ` : '';
  head.textContent = `${KIND_NAMES[kind] || kind}: ${status}${problem.title || 'request failed'}`;
  const detail = document.createElement('code');
  detail.className = 'problem-detail';
  detail.dataset.testid = 'problem-detail';
  detail.textContent = problem.detail || '';
  box.append(head, detail);
  const inputId = problem.inputId || inputForPointer(kind, problem.pointer);
  const input = inputId && $(inputId);
  const extra = [];
  if (input) extra.push(`field: ${fieldName(inputId)}`);
  if (problem.pointer) extra.push(`pointer ${problem.pointer}`);
  if (problem.line) extra.push(`deck line ${problem.line}`);
  if (problem.type) extra.push(problem.type);
  if (extra.length) {
    const meta = document.createElement('div');
    meta.className = 'problem-meta';
    meta.textContent = extra.join(' · ');
    box.append(meta);
  }
  $('problems').append(box);
  if (input) {
    input.classList.add('invalid');
    input.setAttribute('aria-invalid', 'true');
    input.dataset.problemPointer = problem.pointer || '';
    const msg = $(`${inputId}-error`) || input.closest('.field, .upload')?.querySelector('.field-error');
    if (msg) msg.textContent = problem.detail || problem.title || '';
    openSection(input);
    if (document.querySelectorAll('.invalid').length === 1) input.scrollIntoView({ block: 'nearest' });
  }
}
