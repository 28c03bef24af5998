// Checking a typed number against its field's rule, as the server serves it
// (GET /v1/schema/fields: minimum, exclusiveMinimum, maximum,
// exclusiveMaximum, multipleOf), so the page refuses what the server would.

// Tolerances and other tiny numbers read best in exponent form; a bound
// converted to another unit reads to the `decimals` that unit is shown in.
function number(v, decimals = 6) {
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e9)) return String(v);
  return v.toLocaleString('en-US', { maximumFractionDigits: decimals });
}

// The rule's range in words: "more than 0 lb and at most 5,000,000 lb".
export function rangeText(rule) {
  const unit = rule.unit ? ` ${rule.unit}` : '';
  const n = (v) => number(v, rule.decimals);
  const parts = [];
  if (rule.minimum !== undefined) parts.push(`at least ${n(rule.minimum)}${unit}`);
  if (rule.exclusiveMinimum !== undefined) parts.push(`more than ${n(rule.exclusiveMinimum)}${unit}`);
  if (rule.maximum !== undefined) parts.push(`at most ${n(rule.maximum)}${unit}`);
  if (rule.exclusiveMaximum !== undefined) parts.push(`less than ${n(rule.exclusiveMaximum)}${unit}`);
  return parts.join(' and ');
}

// What is wrong with `value` under `rule`, in words, or '' when it passes.
export function ruleProblem(rule, value) {
  if (!rule || rule.type !== 'number') return '';
  if (!Number.isFinite(value)) return 'must be a number';
  const outside =
    (rule.minimum !== undefined && value < rule.minimum) ||
    (rule.exclusiveMinimum !== undefined && value <= rule.exclusiveMinimum) ||
    (rule.maximum !== undefined && value > rule.maximum) ||
    (rule.exclusiveMaximum !== undefined && value >= rule.exclusiveMaximum);
  if (outside) return `must be ${rangeText(rule)}; ${number(value, rule.decimals)} is not`;
  if (rule.multipleOf && Math.abs(value / rule.multipleOf - Math.round(value / rule.multipleOf)) > 1e-9)
    return rule.multipleOf === 1 ? 'must be a whole number' : `must be a multiple of ${number(rule.multipleOf)}`;
  return '';
}
