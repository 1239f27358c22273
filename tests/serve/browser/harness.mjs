// Starts `fewgrasp serve` on a free port and a headless Chromium page on it; stops both.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

export const here = path.dirname(fileURLToPath(import.meta.url));
export const sourceDir = path.resolve(here, '..', '..', '..');

export function fail(message) {
  console.error('FAILED: ' + message);
  process.exitCode = 1;
  throw new Error(message);
}

export function expect(condition, message) { if (!condition) fail(message); console.log('ok: ' + message); }

// `fewgrasp serve` with the given arguments; resolves with its URL once it listens.
// Loading the policy plugins takes seconds, minutes on a loaded machine.
export function startServer(program, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(program, ['serve', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    // However this test process ends (a failure, an exception, a timeout), the server goes with it:
    // servers of earlier runs were once found still running after the test.
    process.on('exit', () => { if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL'); });
    let out = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error('fewgrasp serve did not start in 150 s:\n' + out));
    }, 150000);
    const onData = (d) => {
      out += d;
      const m = out.match(/http:\/\/[0-9.]+:(\d+)\//);
      if (m) { clearTimeout(timer); resolve({ child, url: m[0] }); }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', (d) => { out += d; process.stderr.write(d); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`fewgrasp serve exited with ${code}:\n${out}`)); });
  });
}

// SIGTERM, then SIGKILL if the server has not exited within 5 s.
function stopServer(child) {
  if (child.exitCode !== null || child.signalCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    const force = setTimeout(() => child.kill('SIGKILL'), 5000);
    child.once('exit', () => { clearTimeout(force); resolve(); });
    child.kill('SIGTERM');
  });
}

export async function withBrowser(program, serveArgs, body) {
  const { child, url } = await startServer(program, serveArgs);
  child.removeAllListeners('exit');
  const browser = await puppeteer.launch({
    executablePath: process.env.FEWGRASP_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run'],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 820 });
    page.on('pageerror', (e) => fail('page error: ' + e.message));
    await body(page, url);
  } finally {
    await browser.close();
    await stopServer(child);
  }
}

// Where docs screenshots go when FEWGRASP_SCREENSHOTS names a folder.
export async function screenshot(page, name) {
  const dir = process.env.FEWGRASP_SCREENSHOTS;
  if (!dir) return;
  fs.mkdirSync(dir, { recursive: true });
  await page.screenshot({ path: path.join(dir, name) });
  console.log('screenshot: ' + path.join(dir, name));
}

// The demonstrated grasp (first target grasp) of o1 and o2 in a dataset label file, read with
// a pattern: the test must not share the server's YAML reader to check it.
export function targetGrasps(labelFile) {
  const text = fs.readFileSync(labelFile, 'utf8');
  const out = [];
  for (const branch of [0, 1]) {
    const at = text.search(new RegExp(`branch: ${branch}\\n`));
    const m = text.slice(at).match(/target_grasps:\n\s+- \{point: \d+, part: (\w+), x: ([\d.]+), y: ([\d.]+), angle: ([\d.]+), width: ([\d.]+)/);
    if (at < 0 || !m) fail(`no target grasp of branch ${branch} in ${labelFile}`);
    const id = text.slice(0, at).match(/- id: (\S+)\n[^-]*$/);
    out.push({ part: m[1], x: Number(m[2]), y: Number(m[3]), angle: Number(m[4]), width: Number(m[5]), object: id ? id[1] : null });
  }
  return out;
}
