// Checks every participant page must pass, shared by the browser tests.
import assert from 'node:assert/strict';

// One h1 (the page's title) and first; headings that never skip a level;
// no heading said twice (issue 15: the study title, the phase title and the
// text's own heading used to repeat one another). Returns the shown headings.
export async function assertHeadings(page) {
  const headings = await page.evaluate(() => [...document.querySelectorAll('h1, h2, h3, h4, h5, h6')]
    .filter((h) => h.getClientRects().length > 0)
    .map((h) => ({ level: Number(h.tagName[1]), text: h.textContent.trim() })));
  const levels = headings.map((h) => h.level);
  const said = JSON.stringify(headings);
  assert.equal(levels.filter((l) => l === 1).length, 1, `one h1: ${said}`);
  assert.equal(levels[0], 1, `the h1 comes first: ${said}`);
  levels.forEach((l, i) => assert.ok(i === 0 || l <= levels[i - 1] + 1, `no skipped level: ${said}`));
  const texts = headings.map((h) => h.text.toLowerCase());
  assert.equal(new Set(texts).size, texts.length, `no heading twice: ${said}`);
  return headings;
}
