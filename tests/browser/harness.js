// Shared pieces of the browser tests: start `clicker serve` on an ephemeral
// port with a fresh database, launch Debian's chromium, export CSV.
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

export const clickerBinary = process.env.CLICKER_BINARY;

// Every folder made here is removed when the test file ends passed, and kept
// (its path printed) when it failed, for inspection.
const madeDirs = [];
process.on('exit', (code) => {
  for (const dir of madeDirs) {
    if (code === 0) {
      rmSync(dir, { recursive: true, force: true });
    } else {
      console.error(`kept for inspection: ${dir}`);
    }
  }
});

export function freshDir(tag) {
  const dir = mkdtempSync(join(tmpdir(), `clicker-browser-${tag}-`));
  madeDirs.push(dir);
  return dir;
}

// Resolves to { url, db, stop } once the server prints its address.
export function startServer(dir, extraArgs = []) {
  const db = join(dir, 'db.sqlite');
  const child = spawn(clickerBinary, ['serve', '--listen', '127.0.0.1:0', '--db', db, ...extraArgs], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  return new Promise((resolve, reject) => {
    let seen = '';
    const timer = setTimeout(() => reject(new Error(`server did not start:\n${seen}`)), 15000);
    child.stdout.on('data', (chunk) => {
      seen += chunk;
      const match = /listening on (http:\/\/127\.0\.0\.1:\d+)\//.exec(seen);
      if (match) {
        clearTimeout(timer);
        resolve({
          url: match[1],
          db,
          stop: () => new Promise((done) => {
            child.once('exit', done);
            child.kill('SIGTERM');
          }),
        });
      }
    });
    child.stderr.on('data', (chunk) => { seen += chunk; });
    child.once('exit', (code) => reject(new Error(`server exited with ${code}:\n${seen}`)));
  });
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
}

// Runs `clicker export` and returns the parsed rows of one table.
export function exportTable(db, dir, table) {
  const out = join(dir, 'csv');
  execFileSync(clickerBinary, ['export', '--db', db, '--out', out]);
  return parseCsv(readFileSync(join(out, `${table}.csv`), 'utf8'));
}

// A small RFC 4180 reader for test assertions.
export function parseCsv(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; i += 1) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; i += 1; }
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; }
    else if (c === '\r') { /* CRLF: the LF ends the record */ }
    else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else field += c;
  }
  if (field !== '' || row.length) { row.push(field); rows.push(row); }
  const [header, ...body] = rows;
  return body.map((cells) => Object.fromEntries(header.map((name, i) => [name, cells[i]])));
}
