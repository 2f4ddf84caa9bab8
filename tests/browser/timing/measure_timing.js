// Timing measurement (issue 7, "Tests and measurements"; docs/TIMING.md).
// Not a test: it prints numbers. Headless chromium on loopback trains
// nobody through a 200-step Cleanup block at a fixed 0.5 s
// (tests/browser/studies/training-timing), then reads the stored rows back
// through `clicker export`:
//   training_steps          scheduled_us, sent_us, interval_ms (server time line)
//   training_renders        frame_time_ms: the requestAnimationFrame time of
//                           the frame that drew each step (page clock)
//   training_clock_samples  ping/pong offset and RTT
// and prints the distributions of
//   draw - scheduled   the rAF time mapped onto the server time line with the
//                      lowest-RTT clock offset, minus the step's due time
//   displayed-interval error   (drawn[k+1] - drawn[k]) - interval_ms[k],
//                      page clock only, so no offset error enters it
// as p50 / p99 / max in ms (errors also as |error|).
//
// Usage: CLICKER_BINARY=build/bin/clicker node tests/browser/timing/measure_timing.js [--json]
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadavg, cpus } from 'node:os';
import { freshDir, startServer, launchBrowser, exportTable } from '../harness.js';

const here = dirname(fileURLToPath(import.meta.url));
const study = join(here, '..', 'studies', 'training-timing');
const FRAME_MS = 1000 / 60;

// Nearest-rank percentile of a sorted array.
function percentile(sorted, p) {
  if (sorted.length === 0) return NaN;
  const rank = Math.ceil((p / 100) * sorted.length);
  return sorted[Math.min(sorted.length, Math.max(1, rank)) - 1];
}

function summary(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const abs = values.map(Math.abs).sort((a, b) => a - b);
  return {
    n: values.length,
    min: sorted[0],
    p50: percentile(sorted, 50),
    p99: percentile(sorted, 99),
    max: sorted[sorted.length - 1],
    abs_p50: percentile(abs, 50),
    abs_p99: percentile(abs, 99),
    abs_max: abs[abs.length - 1],
  };
}

async function runBlock(server) {
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const start = await page.request.post(`${server.url}/api/participants`, { data: { query: '' } });
    if (start.status() !== 200) throw new Error(`enrol: ${start.status()} ${await start.text()}`);
    const consent = await page.request.post(`${server.url}/api/phases/0`, { data: { agree: true } });
    if (consent.status() !== 200) throw new Error(`consent: ${consent.status()} ${await consent.text()}`);
    await page.goto(`${server.url}/`);
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true' || document.body.dataset.blockError,
                               null, { timeout: 300000, polling: 1000 });
    const error = await page.evaluate(() => document.body.dataset.blockError);
    if (error) throw new Error(`the block failed: ${error}`);
  } finally {
    await browser.close();
  }
}

async function main() {
  const json = process.argv.includes('--json');
  // The machine's load matters (a starved server thread sends late, a
  // starved renderer draws late): it is printed with the numbers.
  const loadBefore = loadavg()[0];
  const dir = freshDir('timing');
  const server = await startServer(dir, ['--study', study]);
  try {
    await runBlock(server);
  } finally {
    await server.stop();
  }
  const steps = exportTable(server.db, dir, 'tables/training_steps')
    .map((r) => ({ index: Number(r.step_index), scheduled: Number(r.scheduled_us) / 1000,
                   sent: Number(r.sent_us) / 1000, interval: Number(r.interval_ms), paused: Number(r.paused_us) }))
    .sort((a, b) => a.index - b.index);
  const renders = new Map(exportTable(server.db, dir, 'tables/training_renders')
    .map((r) => [Number(r.step_index), { frame: Number(r.frame_time_ms), drawn: Number(r.drawn_ms) }]));
  const samples = exportTable(server.db, dir, 'tables/training_clock_samples')
    .map((r) => ({ rtt: Number(r.rtt_us) / 1000, offset: Number(r.offset_ms) }))
    .sort((a, b) => a.rtt - b.rtt);
  if (samples.length === 0) throw new Error('no clock samples were stored');
  const { offset, rtt } = samples[0]; // page clock minus server time line, ms

  const lateness = [];    // sent - scheduled (server)
  const drawDelay = [];   // draw (mapped) - scheduled
  const drawWork = [];    // performance.now() after drawing - rAF time
  const intervalError = [];
  // The page's share alone: against the times the server actually sent.
  const drawAfterSend = [];
  const intervalVsSent = [];
  let missing = 0;
  for (const step of steps) {
    const render = renders.get(step.index);
    if (!render) { missing += 1; continue; }
    lateness.push(step.sent - step.scheduled);
    drawDelay.push(render.frame - offset - step.scheduled);
    drawWork.push(render.drawn - render.frame);
    drawAfterSend.push(render.frame - offset - step.sent);
    const next = renders.get(step.index + 1);
    const nextStep = steps.find((x) => x.index === step.index + 1);
    // Only whole intervals without a pause inside (this block has none).
    if (next && step.paused === 0) {
      intervalError.push(next.frame - render.frame - step.interval);
      if (nextStep) intervalVsSent.push(next.frame - render.frame - (nextStep.sent - step.sent));
    }
  }
  const result = {
    data_dir: dir, // db.sqlite and csv/ stay there for a closer look
    load_average_1min: { before: loadBefore, after: loadavg()[0], cores: cpus().length },
    steps: steps.length,
    steps_without_render_row: missing,
    clock: { samples: samples.length, best_rtt_ms: rtt, offset_ms: offset,
             worst_rtt_ms: samples[samples.length - 1].rtt },
    send_lateness_ms: summary(lateness),
    draw_minus_scheduled_ms: summary(drawDelay),
    draw_work_ms: summary(drawWork),
    displayed_interval_error_ms: summary(intervalError),
    draw_minus_sent_ms: summary(drawAfterSend),
    displayed_minus_sent_interval_ms: summary(intervalVsSent),
    within_one_frame: intervalError.filter((e) => Math.abs(e) <= FRAME_MS).length,
  };
  if (json) {
    console.log(JSON.stringify(result, null, 2));
    return;
  }
  const f = (x) => (Number.isFinite(x) ? x.toFixed(2).padStart(8) : '     n/a');
  const line = (name, s, abs = false) => console.log(
    `${name.padEnd(34)} n=${String(s.n).padStart(3)}  ` +
    (abs ? `|err| p50 ${f(s.abs_p50)}  p99 ${f(s.abs_p99)}  max ${f(s.abs_max)}   (signed min ${f(s.min)} max ${f(s.max)})`
         : `p50 ${f(s.p50)}  p99 ${f(s.p99)}  max ${f(s.max)}   (min ${f(s.min)})`));
  console.log(`clicker timing: ${result.steps} steps at 0.5 s, headless chromium on loopback; load average ` +
              `${loadBefore.toFixed(1)} before, ${result.load_average_1min.after.toFixed(1)} after, ${cpus().length} cores`);
  console.log(`clock: ${samples.length} ping/pong samples, best RTT ${rtt.toFixed(3)} ms ` +
              `(worst ${result.clock.worst_rtt_ms.toFixed(3)} ms), offset ${offset.toFixed(3)} ms`);
  line('send - scheduled (server, ms)', result.send_lateness_ms);
  line('draw - scheduled (ms)', result.draw_minus_scheduled_ms);
  line('draw work (ms, after rAF)', result.draw_work_ms);
  line('displayed-interval error (ms)', result.displayed_interval_error_ms, true);
  console.log('the page alone (against the actual send times):');
  line('  draw - sent (ms)', result.draw_minus_sent_ms);
  line('  displayed - sent interval (ms)', result.displayed_minus_sent_interval_ms, true);
  console.log(`intervals within one frame (${FRAME_MS.toFixed(1)} ms): ${result.within_one_frame} of ` +
              `${intervalError.length}; target p99 |error| <= ${FRAME_MS.toFixed(1)} ms: ` +
              `${result.displayed_interval_error_ms.abs_p99 <= FRAME_MS ? 'met' : 'NOT met'}`);
  if (missing) console.log(`${missing} steps had no render row`);
  console.log(`rows: ${dir}/csv/tables/`);
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
