// The participant shell end to end in chromium, on the test study in
// tests/browser/studies/flow-basic: a Prolific link, consent, the colour
// check, instructions (with a study image), a survey filled with the
// keyboard only and a reload in the middle (answers kept), the strategy
// prompt, the completion with its redirect to Prolific (intercepted, so
// nothing leaves the machine) and the rows in the exported CSVs. Then the
// other endings: declining, failing the colour check, and starting again
// after completing. Accessibility is checked on every page: each control
// has a visible label, the focused control shows a focus ring, and no
// mouse is used.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { readPlate } from './plate_reader.js';

const studyDir = join(process.env.CLICKER_SOURCE_DIR ?? '.', 'tests/browser/studies/flow-basic');
const webDir = join(process.env.CLICKER_SOURCE_DIR ?? '.', 'web');

function prolificLink(url, pid) {
  return `${url}/?PROLIFIC_PID=${pid}&STUDY_ID=study-1&SESSION_ID=session-${pid}`;
}

// Intercepts every navigation to Prolific and records its URL. The answer
// waits for release(): Chromium keeps the redirecting page until the new
// one answers, so the test can read the outcome page however long it takes
// (the page redirects after 3 s).
async function catchProlific(context) {
  const seen = [];
  let release;
  const released = new Promise((r) => { release = r; });
  await context.route('https://app.prolific.com/**', async (route) => {
    seen.push(route.request().url());
    await released;
    return route.fulfill({ status: 200, contentType: 'text/html', body: '<p>prolific</p>' });
  });
  return { seen, release };
}

async function phaseShown(page, type) {
  await page.waitForFunction((t) => document.body.dataset.phase === t && document.querySelector('#phase-title'),
    type, { timeout: 10000 });
}

// Presses Tab until the focused element matches `selector` (keyboard only).
async function tabTo(page, selector, max = 60) {
  for (let i = 0; i < max; i += 1) {
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${selector}`);
}

// The focused control shows a ring of at least 2px (WCAG 2.4.7).
async function assertFocusRing(page) {
  const ring = await page.evaluate(() => {
    const s = getComputedStyle(document.activeElement);
    return { style: s.outlineStyle, width: parseFloat(s.outlineWidth), tag: document.activeElement.tagName };
  });
  assert.notEqual(ring.style, 'none', `no focus ring on ${ring.tag}`);
  assert.ok(ring.width >= 2, `focus ring on ${ring.tag} is ${ring.width}px`);
}

// Every visible input has a non-empty <label for>, and every radio or
// checkbox sits in a fieldset with a legend.
async function assertLabelled(page) {
  const problems = await page.evaluate(() => {
    const out = [];
    for (const input of document.querySelectorAll('#flow-root input:not([type=hidden]), #flow-root textarea')) {
      const label = input.id ? document.querySelector(`label[for="${input.id}"]`) : null;
      if (!label || label.textContent.trim() === '') out.push(`no label: ${input.id || input.name}`);
      if (input.type === 'radio' || input.type === 'checkbox') {
        const legend = input.closest('fieldset')?.querySelector('legend');
        if (!legend || legend.textContent.trim() === '') out.push(`no fieldset/legend: ${input.id}`);
      }
    }
    return out;
  });
  assert.deepEqual(problems, []);
}

// Text meets WCAG 1.4.3: 4.5:1 against its (first opaque) background, 3:1 for large text.
async function assertContrast(page) {
  const low = await page.evaluate(() => {
    const rgb = (text) => (text.match(/[\d.]+/g) ?? []).map(Number);
    const luminance = ([r, g, b]) => {
      const c = [r, g, b].map((v) => { const x = v / 255; return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4; });
      return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    };
    const background = (node) => {
      for (let n = node; n; n = n.parentElement) {
        const c = rgb(getComputedStyle(n).backgroundColor);
        if (c.length === 3 || (c.length === 4 && c[3] > 0)) return c.slice(0, 3);
      }
      return [255, 255, 255];
    };
    const out = [];
    const selector = '#flow-root :is(h2, h3, p, li, label, legend, button, a, span, strong, em)';
    for (const node of document.querySelectorAll(selector)) {
      if (node.disabled || !node.textContent.trim() || node.closest('[hidden]')) continue;
      const style = getComputedStyle(node);
      const a = luminance(rgb(style.color));
      const b = luminance(background(node));
      const ratio = (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
      const size = parseFloat(style.fontSize);
      const large = size >= 24 || (size >= 18.66 && Number(style.fontWeight) >= 700);
      if (ratio < (large ? 3 : 4.5)) out.push(`${node.tagName}.${node.className} "${node.textContent.slice(0, 30)}" ${ratio.toFixed(2)}`);
    }
    return out;
  });
  assert.deepEqual(low, []);
}

// Checks the focused radio group's option `index` with the keyboard:
// Space picks the first, each arrow press the next.
async function chooseRadio(page, groupFirstId, index) {
  await tabTo(page, `#${groupFirstId}`);
  await page.keyboard.press('Space');
  for (let i = 0; i < index; i += 1) await page.keyboard.press('ArrowDown');
}

async function consent(page, agree) {
  await phaseShown(page, 'consent');
  await assertLabelled(page);
  await assertContrast(page);
  await tabTo(page, agree ? '#consent-agree' : '#consent-decline');
  await assertFocusRing(page);
  await page.keyboard.press('Space');
}

// Answers the colour page right (the plates read from their dots, plate_reader.js, and the
// task colours' rgb) or, with `fail`, "nothing" everywhere.
async function colourCheck(page, { fail = false } = {}) {
  await phaseShown(page, 'colour_vision');
  await assertLabelled(page);
  await assertContrast(page);
  const view = await (await page.request.get(new URL('/api/flow', page.url()).href)).json();
  const params = view.phase.params;
  const byRgb = new Map(params.task_colours.map((c) => [c.rgb, c.value]));
  const questions = [
    ...params.plates.plates.map((p) => ({ id: p.id, choices: p.choices, right: readPlate(p) })),
    ...params.plates.swatches.map((s) => ({ id: s.id, choices: s.choices, right: byRgb.get(s.rgb) })),
  ];
  assert.equal(questions.length, 5, 'one control plate, two red-green plates, two colours');
  assert.equal(await page.locator('canvas.plate').count(), 3);
  for (const q of questions) {
    const want = fail ? 'nothing' : q.right;
    const index = q.choices.indexOf(want);
    assert.ok(index >= 0, `${want} is a choice of ${q.id}`);
    await chooseRadio(page, `cv-${q.id}-0`, index);
    await assertFocusRing(page);
  }
  await tabTo(page, '#colour-submit');
  await page.keyboard.press('Space');
}

test('a Prolific participant walks the whole flow with the keyboard and the rows are stored', async () => {
  const dir = freshDir('flow');
  const server = await startServer(dir, ['--study', studyDir, '--web', webDir]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const { seen: prolific, release: releaseProlific } = await catchProlific(context);
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(prolificLink(server.url, 'pid-complete'));
    await phaseShown(page, 'consent');
    assert.equal(await page.title(), 'A short test study'); // the study's title, from the View
    await consent(page, true);
    await colourCheck(page);

    // Instructions: two pages with Next and Back; the image has its alt text and loads.
    await phaseShown(page, 'instructions');
    const image = page.locator('img.study-image');
    assert.equal(await image.getAttribute('alt'), 'A house with a blue and a green room');
    await page.waitForFunction(() => document.querySelector('img.study-image')?.naturalWidth === 48);
    assert.equal(await page.isVisible('#instructions-back'), false, 'no Back on the first page');
    await tabTo(page, '#instructions-next');
    await assertFocusRing(page);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.querySelector('#page-counter')?.textContent === '2 / 2');
    assert.equal(await page.isVisible('#instructions-back'), true, 'Back appears from the second page on');
    await tabTo(page, '#instructions-next');
    await page.keyboard.press('Space');

    // Survey, first half.
    await phaseShown(page, 'survey');
    await assertLabelled(page);
    await tabTo(page, '#item-age-input');
    await assertFocusRing(page);
    await page.keyboard.type('34');
    await chooseRadio(page, 'item-gender-0', 4); // "Prefer to self-describe" (other)
    await tabTo(page, '#item-gender-other-text');
    await page.keyboard.type('agender');
    await tabTo(page, '#item-techniques-0');
    await page.keyboard.press('Space'); // clicker training
    await assertFocusRing(page);
    await chooseRadio(page, 'item-attention-0', 0); // "Strongly disagree", as instructed

    // Reload in the middle: the same page, with the answers kept.
    await page.reload();
    await phaseShown(page, 'survey');
    assert.equal(await page.inputValue('#item-age-input'), '34');
    assert.equal(await page.isChecked('#item-gender-4'), true);
    assert.equal(await page.inputValue('#item-gender-other-text'), 'agender');
    assert.equal(await page.isChecked('#item-techniques-0'), true);
    assert.equal(await page.isChecked('#item-attention-0'), true);

    // Second half; the pet's name is left out first: the error is stated in text.
    await chooseRadio(page, 'item-games-0', 3); // "Agree"
    await tabTo(page, '#survey-submit');
    await page.keyboard.press('Space');
    await page.waitForFunction(() => !document.querySelector('#error-summary').hidden);
    assert.equal(await page.locator('#error-summary h3').textContent(), 'Please check these answers:');
    assert.deepEqual(await page.locator('#error-summary li').allTextContents(),
      ['The name of a pet you would likePlease answer this question.']);
    assert.equal(await page.locator('#item-pet-error').textContent(), 'Please answer this question.');
    assert.equal(await page.getAttribute('#item-pet-input', 'aria-invalid'), 'true');
    await assertContrast(page); // the errors too
    assert.equal(await page.evaluate(() => document.activeElement.id), 'error-summary');
    await tabTo(page, '#item-pet-input');
    await page.keyboard.type('Rex');
    await tabTo(page, '#item-comments-input');
    await page.keyboard.type('Nothing more. ');
    // A paste is recorded by item, time and length (the text itself is not stored).
    await page.evaluate(() => {
      const data = new DataTransfer();
      data.setData('text/plain', 'pasted words');
      document.activeElement.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
    });
    await page.keyboard.insertText('pasted words'); // what the browser's paste would insert
    await tabTo(page, '#survey-submit');
    await page.keyboard.press('Space');

    // The prompt names the condition's colour (filled in by the server).
    await phaseShown(page, 'prompt');
    await assertLabelled(page);
    const question = await page.locator('label[for=prompt-text]').textContent();
    assert.match(question, /^Please describe how you would train a (blue|green) dog\.$/);
    await tabTo(page, '#prompt-text');
    await page.keyboard.type('Reward every step towards the room.');
    await tabTo(page, '#prompt-submit');
    await page.keyboard.press('Space');

    // Completion: the code is shown, then the redirect carries it.
    await phaseShown(page, 'completion');
    await assertContrast(page);
    assert.equal(await page.locator('#completion-code').textContent(), 'CFLOWDONE');
    releaseProlific();
    await page.waitForURL('https://app.prolific.com/**', { timeout: 10000 });
    assert.deepEqual(prolific, ['https://app.prolific.com/submissions/complete?cc=CFLOWDONE']);
    assert.deepEqual(errors, []);

    // A second start with the same PROLIFIC_PID (a fresh browser, no cookie).
    const again = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const second = await again.newPage();
    await second.goto(prolificLink(server.url, 'pid-complete'));
    await phaseShown(second, 'outcome');
    assert.equal(await second.evaluate(() => document.body.dataset.outcome), 'already_done');
    assert.equal(await second.locator('#phase-title').textContent(), 'You have already taken part');
    assert.equal(await second.locator('#completion-code').count(), 0);
    await again.close();

    // The rows, through `clicker export`.
    const participants = exportTable(server.db, dir, 'tables/participants');
    assert.equal(participants.length, 1);
    const pid = participants[0].participant_id;
    assert.equal(participants[0].status, 'completed');
    // External ids appear only in payments.csv (never in the raw tables), the completion list.
    const payments = exportTable(server.db, dir, 'payments');
    assert.equal(payments.length, 1);
    assert.equal(payments[0].participant_id, 'pid-complete');
    assert.equal(payments[0].session_ref, 'session-pid-complete');
    assert.equal(payments[0].completed, '1');
    assert.ok(!readFileSync(join(dir, 'csv', 'tables', 'participants.csv'), 'utf8').includes('pid-complete'));
    const consents = exportTable(server.db, dir, 'tables/consents');
    assert.deepEqual([consents[0].participant_id, consents[0].version, consents[0].agreed], [pid, 'flow-basic-consent-1', '1']);
    const screenings = exportTable(server.db, dir, 'tables/screenings');
    assert.equal(screenings[0].passed, '1');
    const answers = Object.fromEntries(exportTable(server.db, dir, 'tables/survey_responses').map((r) => [r.item_id, r]));
    assert.equal(answers.age.value, '34');
    assert.equal(answers.gender.value, '"other"');
    assert.equal(answers.gender.other_text, 'agender');
    assert.equal(answers.techniques.value, '["clicker"]');
    assert.equal(answers.attention.value, '"1"');
    assert.equal(answers.attention.attention_check, '1');
    assert.equal(answers.attention.attention_pass, '1');
    assert.equal(answers.games.value, '"4"');
    assert.equal(answers.pet.value, '"Rex"');
    assert.equal(answers.comments.value, '"Nothing more. pasted words"');
    const pastes = exportTable(server.db, dir, 'tables/paste_events');
    assert.equal(pastes.length, 1);
    assert.deepEqual([pastes[0].item_id, pastes[0].length], ['comments', '12']);
    const results = exportTable(server.db, dir, 'tables/phase_results');
    const survey = results.find((r) => r.phase_type === 'survey');
    assert.ok(Number(survey.time_on_page_ms) > 0, 'time on page is stored');
    const prompt = results.find((r) => r.phase_type === 'prompt');
    assert.equal(JSON.parse(prompt.result).text, 'Reward every step towards the room.');
  } finally {
    await browser.close();
    await server.stop();
  }
});

test('declining, failing the colour check, and the study files a page may not read', async () => {
  const dir = freshDir('flow-endings');
  const server = await startServer(dir, ['--study', studyDir, '--web', webDir]);
  const browser = await launchBrowser();
  try {
    // Declining: the declined page, no code, no redirect.
    const declineContext = await browser.newContext({ viewport: { width: 390, height: 800 } });
    const { seen: declinePrompts } = await catchProlific(declineContext);
    const decline = await declineContext.newPage();
    await decline.goto(prolificLink(server.url, 'pid-decline'));
    await consent(decline, false);
    await phaseShown(decline, 'outcome');
    assert.equal(await decline.evaluate(() => document.body.dataset.outcome), 'declined');
    assert.equal(await decline.locator('#phase-title').textContent(), 'You did not consent');
    assert.equal(await decline.locator('#completion-code').count(), 0);
    await decline.waitForTimeout(3500);
    assert.deepEqual(declinePrompts, []);
    await declineContext.close();

    // Failing the colour check: screened out, with the screening code and redirect.
    const failContext = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const { seen: failPrompts, release: releaseFail } = await catchProlific(failContext);
    const fail = await failContext.newPage();
    await fail.goto(prolificLink(server.url, 'pid-screen'));
    await consent(fail, true);
    await colourCheck(fail, { fail: true });
    await phaseShown(fail, 'outcome');
    assert.equal(await fail.evaluate(() => document.body.dataset.outcome), 'screened_out');
    assert.equal(await fail.locator('#completion-code').textContent(), 'CFLOWSCREEN');
    releaseFail();
    await fail.waitForURL('https://app.prolific.com/**', { timeout: 10000 });
    assert.deepEqual(failPrompts, ['https://app.prolific.com/submissions/complete?cc=CFLOWSCREEN']);
    await failContext.close();

    const statuses = exportTable(server.db, dir, 'tables/participants').map((p) => p.status).sort();
    assert.deepEqual(statuses, ['declined', 'screened_out']);

    // A refused link states the problem in the study's words.
    const refusedContext = await browser.newContext();
    const refused = await refusedContext.newPage();
    await refused.goto(`${server.url}/?PROLIFIC_PID=&STUDY_ID=study-1`);
    await phaseShown(refused, 'link-refused');
    assert.equal(await refused.locator('#phase-title').textContent(),
      'This study link cannot be used. Please open the link from Prolific again.');
    await refusedContext.close();

    // Study files: images only, only inside the study folder.
    const files = await browser.newContext();
    const get = async (path) => (await files.request.get(`${server.url}${path}`)).status();
    assert.equal(await get('/study/images/rooms.png'), 200);
    assert.equal(await get('/study/study.json'), 404);
    assert.equal(await get('/study/texts/consent.md'), 404);
    // (Dot segments are resolved by the URL parser before they leave the
    // browser; the server's decoding is checked in api_unit_test.)
    assert.equal(await get('/study/images%5crooms.png'), 400);
    const image = await files.request.get(`${server.url}/study/images/rooms.png`);
    assert.equal(image.headers()['content-type'], 'image/png');
    assert.equal(image.headers()['x-content-type-options'], 'nosniff');
    await files.close();
  } finally {
    await browser.close();
    await server.stop();
  }
});
