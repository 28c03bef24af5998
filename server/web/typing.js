// Each number checked as it is typed, against the server's rule for its field.
import { $ } from './dom.js';
import { RULES } from './fields.js';
import { fieldProblem, formSource } from './inputs.js';

// Marks an input bad (with the words under it) or clears its mark.
export function markInput(id, words) {
  const input = $(id);
  if (!input) return;
  input.classList.toggle('invalid', Boolean(words));
  if (words) input.setAttribute('aria-invalid', 'true');
  else input.removeAttribute('aria-invalid');
  const msg = $(`${id}-error`) || input.closest('.field, .upload')?.querySelector('.field-error');
  if (msg) msg.textContent = words;
}

function check(id) {
  const problem = fieldProblem(formSource, id);
  markInput(id, problem ? `${$(id).labels?.[0]?.dataset.fieldName ?? id} ${problem}.` : '');
  return problem;
}

// Every checked input that is wrong now, in the form's order: [id, what is wrong].
export function checkAll() {
  return Object.keys(RULES).filter((id) => !$(`${id}-row`)?.hidden).map((id) => [id, check(id)]).filter(([, problem]) => problem);
}

export function watchTyping(form) {
  form.addEventListener('input', (e) => {
    const id = e.target.id;
    if (RULES[id]) check(id);
    // A choice that a rule depends on (the atmosphere, the accuracy mode): its dependants again.
    for (const [other, rule] of Object.entries(RULES)) if (rule.onlyWith?.id === id && $(other).value !== '') check(other);
  });
}
