// Number formatting for the results, tables and charts.

export function fmt(v, decimals) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '—';
  return v.toLocaleString('en-US', { minimumFractionDigits: decimals, maximumFractionDigits: decimals });
}
export const kt = (v) => fmt(v, 2);
export const ft = (v) => fmt(v, 1);
export const sec = (v) => fmt(v, 2);
export const deg = (v) => fmt(v, 3);

export const lb = (v) => fmt(v, 0);
