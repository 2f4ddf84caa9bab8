// Downloads through export jobs: start a job (POST, with the CSRF token),
// poll its progress, then fetch the finished file and hand it to the browser.
import { el } from './dom.js';
import { csrfToken } from './session.js';

const status = () => document.getElementById('download-status');

function saveBlob(blob, name) {
  const url = URL.createObjectURL(blob);
  const link = el('a', { href: url, download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

function describe(job) {
  if (job.state === 'running') {
    const total = job.rows_total ? ` of ${job.rows_total}` : '';
    return `Exporting ${job.file}: ${job.rows_done}${total} rows written…`;
  }
  if (job.state === 'failed') return `${job.file} could not be exported: ${job.error}.`;
  return `${job.file} is ready (${job.rows_done} rows).`;
}

export async function download(fileName, study) {
  const line = status();
  line.textContent = `Starting the export of ${fileName}…`;
  try {
    const started = await fetch('../api/researcher/export-jobs', {
      method: 'POST',
      credentials: 'same-origin',
      headers: { 'Content-Type': 'application/json', 'X-CSRF-Token': await csrfToken() },
      body: JSON.stringify({ file: fileName, study }),
    });
    let job = await started.json();
    if (!started.ok) {
      line.textContent = `${fileName} could not be exported: ${job.error}.`;
      return;
    }
    while (job.state === 'running') {
      line.textContent = describe(job);
      await new Promise((resolve) => { setTimeout(resolve, 500); });
      const polled = await fetch(`../api/researcher/export-jobs/${job.id}`, { credentials: 'same-origin' });
      job = await polled.json();
      if (!polled.ok) throw new Error(job.error);
    }
    line.textContent = describe(job);
    if (job.state !== 'done') return;
    const file = await fetch(`../api/researcher/export-jobs/${job.id}/file`, { credentials: 'same-origin' });
    if (!file.ok) throw new Error(`status ${file.status}`);
    saveBlob(await file.blob(), fileName);
  } catch (error) {
    line.textContent = `${fileName} could not be exported (${error.message}); try again.`;
  }
}

// One button per export file.
export function fillDownloads(list, files, currentStudy) {
  list.replaceChildren(...files.map((f) => {
    const button = el('button', { type: 'button', class: 'link' }, f.name);
    button.addEventListener('click', () => download(f.name, currentStudy()));
    return el('li', {}, button, ` ${f.description}`);
  }));
}
