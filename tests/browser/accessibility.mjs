// axe-core over every state the test visits (initial, result, error, deck,
// phone): no serious or critical violation; the controls and the charts'
// data reachable from the keyboard.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { h, T, repo, sample, run, axeViolations, openPage } from './harness.mjs';

async function clean(page, state) {
  const found = await axeViolations(page);
  assert.deepEqual(found, [], `${state}: ${JSON.stringify(found, null, 1)}`);
}

export function accessibilityTests() {
  test('axe-core: no serious or critical violation in the initial, result, error, deck and phone states', T, async () => {
    const fresh = await openPage('/');
    await clean(fresh, 'initial');
    await fresh.close();

    const page = h.page;
    await sample();
    for (const id of ['takeoff-history-chart', 'weight-chart']) await page.getByTestId(id).locator('details.chart-table summary').click();
    await clean(page, 'result');

    await page.locator('#w-runway_length_available_ft').fill('-100');
    await run();
    await page.locator('#c-weight_lb').fill('-5');
    await clean(page, 'error');
    await page.locator('#c-weight_lb').fill('135000');
    await page.locator('#w-runway_length_available_ft').fill('3200');

    await page.locator('#deck-file').setInputFiles(path.join(repo, 'tests/data/sample-deck.txt'));
    await page.getByTestId('deck-results').waitFor();
    await clean(page, 'deck');
    await page.getByTestId('close-deck').click();
    await sample();

    const phone = await openPage('/', { width: 360, height: 760 });
    await sample(phone);
    await clean(phone, 'phone');
    await phone.close();
  });

  test('the keyboard reaches the run buttons, the TOLD card\'s actions and each chart\'s zoom, values and data table', T, async () => {
    const page = h.page;
    await page.locator('body').focus();
    const reached = new Set();
    const wanted = [/^button\|run$/, /^button\|sample-case$/, /^button\|print$/, /^button\|copy-link$/, /^button\|Takeoff time history: zoom in$/,
      /^div\|Takeoff time history, .*arrows/, /^summary\|Data table$/, /^button\|Field lengths against weight: reset zoom$/];
    const has = (pattern) => [...reached].some((w) => pattern.test(w));
    for (let i = 0; i < 400 && !wanted.every(has); i++) {
      await page.keyboard.press('Tab');
      const who = await page.evaluate(() => {
        const e = document.activeElement;
        return e ? `${e.tagName.toLowerCase()}|${e.dataset.testid || e.getAttribute('aria-label') || e.textContent.trim().slice(0, 30)}` : '';
      });
      reached.add(who);
    }
    for (const p of wanted)
      assert.ok(has(p), `${p} not reached by Tab: ${[...reached].slice(0, 80).join(' ; ')}`);
  });
}
