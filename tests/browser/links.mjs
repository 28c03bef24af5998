// The case lives in the URL: a reload or a pasted link brings the same case
// back and runs it; a case pinned for comparison rides along and is shown
// beside the current one with the differences marked.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { h, T, run, sample, settled, shown, openPage } from './harness.mjs';

const FIGURES = ['v1-kt', 'vr-kt', 'vlof-kt', 'balanced-field-ft', 'landing-total-ft', 'approach-speed-kt', 'takeoff-limit-lb', 'landing-limit-lb',
  'told-v1', 'told-field', 'told-landing-field'];
const INPUTS = ['c-weight_lb', 'c-runway_altitude_ft', 'c-atmosphere', 'c-headwind_kt', 't-flap_deg', 'w-runway_length_available_ft', 'a-mode'];

async function figures(page) {
  return Object.fromEntries(await Promise.all(FIGURES.map(async (id) => [id, (await shown(id, page)).trim()])));
}

export function linkTests() {
  test('a link round trip: set inputs, read the URL, open it in a new page, the same inputs and figures', T, async () => {
    const page = h.page;
    await sample();
    await page.locator('#c-weight_lb').fill('128000');
    await page.locator('#c-runway_altitude_ft').fill('1000');
    await page.locator('#c-atmosphere').selectOption('standard');
    await page.locator('#c-headwind_kt').fill('10');
    await page.locator('#t-flap_deg').fill('30');
    await page.locator('#w-runway_length_available_ft').fill('2900');
    await run();
    await settled();
    const url = page.url();
    assert.match(url, /[?&]c-weight_lb=128000(&|$)/);
    const inputs = Object.fromEntries(await Promise.all(INPUTS.map(async (id) => [id, await page.locator(`#${id}`).inputValue()])));
    const expected = await figures(page);
    assert.notEqual(expected['v1-kt'], '—');

    const other = await openPage(new URL(url).search);
    await other.waitForSelector('body[data-state="done"]');
    await settled(other);
    for (const id of INPUTS) assert.equal(await other.locator(`#${id}`).inputValue(), inputs[id], id);
    assert.deepEqual(await figures(other), expected);
    // A reload is the same link.
    await other.reload();
    await other.waitForSelector('body[data-ready="true"]');
    await settled(other);
    assert.deepEqual(await figures(other), expected);
    await other.close();
  });

  test('two cases side by side: pin one, change the case, the differences are marked; the pair survives a reload', T, async () => {
    const page = h.page;
    await sample();
    await page.getByTestId('pin').click();
    await page.locator('#c-weight_lb').fill('140000');
    await run();
    await page.waitForSelector('[data-testid="compare"]:not([hidden])');
    const rows = async (p) => p.getByTestId('compare-row').evaluateAll((trs) =>
      Object.fromEntries(trs.map((tr) => [tr.cells[0].firstChild.textContent.trim(), { a: tr.cells[1].textContent, b: tr.cells[2].textContent, differs: tr.dataset.differs }])));
    const seen = await rows(page);
    assert.deepEqual(seen['Gross weight (lb)'], { a: '135000', b: '140000', differs: 'true' });
    assert.equal(seen.V1.differs, 'true');
    assert.equal(seen['Balanced field length'].differs, 'true');
    assert.ok(!('Runway altitude (ft)' in seen), 'an input the cases share is not listed');
    assert.ok(await page.locator('tr.differs .differs-flag').first().isVisible());
    assert.match(page.url(), /[?&]pin=/);

    const again = await openPage(new URL(page.url()).search);
    await settled(again);
    await again.waitForSelector('[data-testid="compare"]:not([hidden])');
    assert.deepEqual(await rows(again), seen);
    await again.close();
    await page.getByTestId('unpin').click();
    assert.ok(!/[?&]pin=/.test(page.url()));
    await sample();
  });
}
