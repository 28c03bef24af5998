// Phones: the answer first, no page wider than the screen, tables that scroll
// inside themselves, chart text that stays readable.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { h, T, repo, artifacts, sample, openPage } from './harness.mjs';

// The smallest text the charts show, in CSS pixels: their HTML text, their SVG text scaled as drawn, and their canvas text.
async function smallestChartText(page) {
  return page.evaluate(() => {
    const sizes = [];
    for (const fig of document.querySelectorAll('.chart-card')) {
      for (const e of fig.querySelectorAll('*')) {
        const own = [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
        if (!own || !e.getClientRects().length) continue;
        const px = parseFloat(getComputedStyle(e).fontSize);
        const svg = e.closest('svg');
        sizes.push(svg ? px * svg.getScreenCTM().a : px);
      }
    }
    return Math.min(...sizes, ...(window.__canvasTextPx || []));
  });
}

export function phoneTests() {
  for (const width of [360, 390]) {
    test(`a ${width} px phone: no sideways scroll, the answer first, chart text of 10 px or more, tables that scroll inside`, T, async () => {
      const page = await openPage('/', { width, height: 760 });
      await sample(page);
      await page.evaluate(() => (window.__canvasTextPx = []));
      await page.evaluate(() => window.dispatchEvent(new Event('resize')));
      await page.getByTestId('weight-chart').scrollIntoViewIfNeeded();
      await page.waitForTimeout(200); // a redraw at the new size
      const wide = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(wide <= width, `the page is ${wide} px wide on a ${width} px screen`);
      const smallest = await smallestChartText(page);
      assert.ok(smallest >= 10, `chart text as small as ${smallest.toFixed(1)} px`);

      await page.locator('#deck-file').setInputFiles(path.join(repo, 'tests/data/sample-deck.txt'));
      await page.getByTestId('deck-results').waitFor();
      const after = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(after <= width, `with the deck's tables the page is ${after} px wide`);
      const table = await page.getByTestId('deck-run').first().locator('.table-scroll').evaluate((e) => [e.scrollWidth, e.clientWidth]);
      assert.ok(table[0] > table[1], `the deck table scrolls inside itself: ${table}`);
      const toldTop = (await page.getByTestId('told-card').boundingBox()).y + (await page.evaluate(() => window.scrollY));
      const formTop = (await page.locator('#inputs').boundingBox()).y + (await page.evaluate(() => window.scrollY));
      assert.ok(toldTop < formTop && toldTop < 200, `the TOLD card starts at ${toldTop} px, the form at ${formTop} px`);
      if (width === 360) {
        // The runway inputs open, with a reported wind's fields showing: still no sideways scroll.
        await page.locator('#runway-group > summary').click();
        await page.locator('#c-wind_kind').selectOption('reported');
        await page.locator('#r-surface').selectOption('rcam');
        const open = await page.evaluate(() => document.documentElement.scrollWidth);
        assert.ok(open <= width, `with the runway inputs open the page is ${open} px wide`);
        assert.ok(await page.locator('#c-wind_gust_kt').isVisible() && await page.locator('#r-rcam').isVisible());
        await page.locator('#c-wind_kind').selectOption('component');
        await page.locator('#r-surface').selectOption('rules');
        await page.locator('#runway-group > summary').click();
        await page.getByTestId('close-deck').click();
        await page.evaluate(() => window.scrollTo(0, 0));
        await page.screenshot({ path: path.join(artifacts, 'phone.png'), fullPage: false });
      }
      await page.close();
    });
  }
}
