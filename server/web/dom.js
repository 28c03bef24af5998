// Looking up page elements and setting their text.

export const $ = (id) => document.getElementById(id);

export function setText(id, text) {
  const e = $(id);
  if (e) e.textContent = text;
}
