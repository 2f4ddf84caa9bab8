// Screenshots of every page of each shipped study at 1280x720, for the
// study READMEs (a tool, not a test: run by screenshots.sh). For each study
// a Prolific participant goes through the whole flow with real clicks and
// keys (study_walker.js, then every training block to its end), and other
// participants reach the other endings at the same time: declining,
// failing the colour check and failing the verification twice (need-for-
// speed), and opening the link again after completing. Each page is saved
// as studies/<name>/screenshots/NN-<page>.jpg (the whole page, 1280 pixels
// wide), listed in studies/<name>/screenshots/index.md. need-for-speed's
// instructions picture of the training screen (images/training_screen.png,
// and its variants' copies) is taken from its tutorial here too.
//
// The abandoned page is not shown: it needs the study's timeout (hours) of
// inactivity. Training blocks run at the study's speed, so action-
// assignment's two 200-step blocks take about 7 minutes each.
import { copyFileSync, cpSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { randomUUID } from 'node:crypto';
import { freshDir, startServer, launchBrowser } from './harness.js';
import { consent, flowView, nextPhase, phaseKey, pressAcked, waitForStep, walk, watchFrames,
         watchPractice } from './study_walker.js';

const source = resolve(process.env.CLICKER_SOURCE_DIR ?? '.');
const VIEWPORT = { width: 1280, height: 720 };
const slug = (text) => String(text).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 48);

class Album {
  constructor(study) {
    this.dir = join(source, 'studies', study, 'screenshots');
    rmSync(this.dir, { recursive: true, force: true });
    mkdirSync(this.dir, { recursive: true });
    this.shots = [];
  }

  // `what` names the page; endings (declined, screened out...) sort after the flow.
  async take(page, what, title) {
    const ending = what.startsWith('outcome, ');
    const n = ending ? `z${this.shots.filter((x) => x.ending).length + 1}` : String(this.shots.filter((x) => !x.ending).length + 1).padStart(2, '0');
    const shot = { file: `${n}-${slug(what)}.jpg`, what, title: await title, ending };
    this.shots.push(shot); // numbered before the (slow) picture, so pictures taken meanwhile get the next number
    await page.screenshot({ path: join(this.dir, shot.file), fullPage: true, type: 'jpeg', quality: 80 });
    console.log(`  ${shot.file}  ${shot.title}`);
  }

  write(study) {
    const lines = [`# ${study}: every page, as a participant sees it at 1280x720`, '',
      'Made by `tests/browser/screenshots.sh` (do not edit by hand). Each picture is the whole page, 1280 pixels wide.', ''];
    const sorted = [...this.shots].sort((x, y) => x.file.localeCompare(y.file));
    for (const shot of sorted) lines.push(`- [${shot.file}](${shot.file}): ${shot.what}: ${shot.title}`);
    writeFileSync(join(this.dir, 'index.md'), `${lines.join('\n')}\n`);
  }
}

// Trains a block to its end: the press a tutorial prompt asks for, a few
// presses otherwise, then Finish (confirmed) once available, or the block's
// own limit.
async function trainBlock(page, phase, frames, shoot) {
  await waitForStep(page, 2);
  const block = phase.params.block;
  if (block.input === 'action') {
    await page.locator('#trainer').focus();
    await pressAcked(page, frames, () => page.keyboard.press('ArrowUp'));
  } else {
    const name = block.labels?.reward ?? 'Reward';
    await pressAcked(page, frames, () => page.getByRole('button', { name, exact: true }).click());
  }
  await shoot(`training, ${phase.id}`);
  if (block.stop?.finish_button) {
    await page.waitForFunction(() => document.querySelector('#finish')?.getAttribute('aria-disabled') === 'false', null,
      { timeout: 120000 });
    await page.getByRole('button', { name: block.labels?.finish ?? 'Finish training', exact: true }).click();
    const dialog = page.getByRole('dialog');
    await dialog.waitFor();
    if (phase.id === 'train.1.1' || phase.id === 'train.1') await shoot('the Finish training dialog');
    await dialog.getByRole('button', { name: block.labels?.finish_confirm ?? 'Yes, finish' }).click();
  }
  await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 15 * 60000 });
}

// need-for-speed's instructions show the training screen: taken from its
// tutorial at the first step, on a copy of the study without the picture
// (the study does not load while a text names a missing image).
async function trainingScreenPicture(browser) {
  const copy = freshDir('screenshots-picture');
  cpSync(join(source, 'studies/need-for-speed'), copy, { recursive: true });
  for (const f of readdirSync(join(copy, 'text'))) {
    const text = readFileSync(join(copy, 'text', f), 'utf8');
    writeFileSync(join(copy, 'text', f), text.split('\n').filter((l) => !l.startsWith('![')).join('\n'));
  }
  const server = await startServer(freshDir('screenshots-picture-db'), ['--study', copy]);
  try {
    const { context, page } = await newParticipant(browser, server, `pid-picture-${randomUUID().slice(0, 6)}`);
    const frames = watchFrames(page);
    await walk(page, { frames, practiceViews: watchPractice(page), log: [], pages: [], handlers: {
      tutorial: async (p) => {
        await waitForStep(p, 0);
        const file = join(source, 'studies/need-for-speed/images/training_screen.png');
        mkdirSync(dirname(file), { recursive: true });
        await p.locator('#training-root').screenshot({ path: file });
        for (const variant of readdirSync(join(source, 'studies')).filter((d) => d.startsWith('need-for-speed-'))) {
          mkdirSync(join(source, 'studies', variant, 'images'), { recursive: true });
          copyFileSync(file, join(source, 'studies', variant, 'images/training_screen.png'));
        }
        return true;
      },
    } });
    await context.close();
  } finally {
    await server.stop();
  }
}

async function newParticipant(browser, server, pid) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  await context.route('https://app.prolific.com/**', (route) => route.fulfill({ status: 200, body: 'prolific' }));
  const page = await context.newPage();
  page.setDefaultTimeout(20000);
  await page.goto(`${server.url}/?PROLIFIC_PID=${pid}&STUDY_ID=s&SESSION_ID=${randomUUID().slice(0, 8)}`);
  await page.waitForFunction(() => document.querySelector('#phase-title'));
  return { context, page };
}

// The whole flow: every page, every block.
async function wholeFlow(browser, server, album, pid) {
  const { context, page } = await newParticipant(browser, server, pid);
  const frames = watchFrames(page);
  const practiceViews = watchPractice(page);
  const log = [];
  const pages = [];
  const title = () => page.locator('#phase-title').textContent();
  const onPage = async (p, record) => {
    if (record.type === 'tutorial') {
      // Shot while a prompt asks for a press (the walker answers it meanwhile).
      p.waitForFunction(() => document.querySelector('#tutorial-prompt')?.dataset.state === 'asking', null, { timeout: 60000 })
        .then(async () => album.take(p, 'tutorial, a prompt asking for feedback', await title()), () => {});
    } else if (record.type === 'verification') {
      waitForStep(p, 3).then(async () => album.take(p, `verification, attempt ${(await flowView(p)).phase.attempt + 1}`, await title()), () => {});
    } else if (record.type === 'practice_control' || record.type === 'practice_feedback') {
      await album.take(p, `${record.type}, ${record.id}`, record.title);
      // And the game itself once it runs (the walker presses Start).
      p.locator('#practice-area').waitFor({ timeout: 60000 })
        .then(() => p.waitForTimeout(600))
        .then(async () => album.take(p, `${record.type}, ${record.id}, the game`, await title()), () => {});
    } else if (record.type === 'instructions') {
      await album.take(p, `instructions, ${record.title}`, record.title);
    } else if (record.type !== 'training') {
      await album.take(p, record.id ? `${record.type}, ${record.id}` : record.type, record.title);
    }
  };
  const handlers = {
    prompt: async (p) => {
      await p.locator('#prompt-text').fill('I rewarded the moves I liked and punished the others.');
      await p.click('#prompt-submit');
      return false;
    },
    completion: async () => true,
  };
  for (;;) {
    const phase = await walk(page, { frames, practiceViews, log, pages, onPage, handlers });
    if (phase.type === 'completion') break;
    const key = await phaseKey(page);
    await trainBlock(page, phase, frames, (what) => album.take(page, what, title()));
    await nextPhase(page, key, 30000);
  }
  await context.close();
}

async function endings(browser, server, album, study) {
  const jobs = [];
  // Declining.
  jobs.push((async () => {
    const { context, page } = await newParticipant(browser, server, `pid-decline-${randomUUID().slice(0, 6)}`);
    await page.click('#consent-decline');
    await page.waitForFunction(() => document.body.dataset.outcome === 'declined');
    await album.take(page, 'outcome, declined', await page.locator('#phase-title').textContent());
    await context.close();
  })());
  if (study === 'need-for-speed') {
    // Failing the colour check.
    jobs.push((async () => {
      const { context, page } = await newParticipant(browser, server, `pid-screen-${randomUUID().slice(0, 6)}`);
      await consent(page);
      await page.waitForFunction(() => document.body.dataset.phase === 'colour_vision');
      for (const label of await page.locator('.colour-item .choice:last-child label').all()) await label.click();
      await page.click('#colour-submit');
      await page.waitForFunction(() => document.body.dataset.outcome === 'screened_out');
      await album.take(page, 'outcome, screened out', await page.locator('#phase-title').textContent());
      await context.close();
    })());
  }
  await Promise.all(jobs);
}

// Failing the verification twice: each attempt runs its 60 steps without a press.
async function excluded(browser, server, album) {
  const { context, page } = await newParticipant(browser, server, `pid-excluded-${randomUUID().slice(0, 6)}`);
  await walk(page, { frames: watchFrames(page), practiceViews: watchPractice(page), log: [], pages: [], handlers: {
    verification: async (p, phase) => {
      await p.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 5 * 60000 });
      if ((phase.attempt ?? 0) + 1 < phase.params.attempts) {
        for (let t = 0; t < 300 && ((await flowView(p)).phase.attempt ?? 0) === (phase.attempt ?? 0); t += 1) {
          await p.waitForTimeout(100);
        }
        return 'again';
      }
      await p.waitForFunction(() => document.body.dataset.outcome === 'excluded', null, { timeout: 5 * 60000 });
      return true;
    },
  } });
  await album.take(page, 'outcome, excluded', await page.locator('#phase-title').textContent());
  await context.close();
}

async function shootStudy(browser, name) {
  console.log(`${name}:`);
  const dir = freshDir(`screenshots-${name}`);
  const server = await startServer(dir, ['--study', join(source, 'studies', name)]);
  const album = new Album(name);
  try {
    const pid = `pid-shots-${randomUUID().slice(0, 6)}`;
    const side = [endings(browser, server, album, name)];
    if (name === 'need-for-speed') side.push(excluded(browser, server, album));
    await wholeFlow(browser, server, album, pid);
    await Promise.all(side);
    // Opening the link again after completing.
    const { context, page } = await newParticipant(browser, server, pid);
    await page.waitForFunction(() => document.body.dataset.outcome === 'already_done');
    await album.take(page, 'outcome, already taken part', await page.locator('#phase-title').textContent());
    await context.close();
    album.write(name);
  } finally {
    await server.stop();
  }
}

// `--picture`: only need-for-speed's picture of the training screen.
const args = process.argv.slice(2);
const pictureOnly = args.includes('--picture');
const named = args.filter((a) => !a.startsWith('--'));
const studies = named.length ? named : ['need-for-speed', 'learning-from-nothing', 'action-assignment'];
const browser = await launchBrowser();
try {
  if (pictureOnly || studies.includes('need-for-speed')) await trainingScreenPicture(browser);
  if (!pictureOnly) for (const name of studies) await shootStudy(browser, name);
} finally {
  await browser.close();
}
