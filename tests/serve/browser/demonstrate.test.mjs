// The Demonstrate page, driven by clicks in headless Chromium: open a dataset's task folder,
// mark o1 and o2 with press-and-drag on two frames, save, and `fewgrasp dataset check` accepts it.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { expect, fail, screenshot, targetGrasps, withBrowser } from './harness.mjs';

const [program, dataset, out] = process.argv.slice(2);
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });

async function clickEntry(page, listId, text) {
  await page.waitForFunction((id, t) => [...document.querySelectorAll(`#${id} li`)].some((li) => li.textContent === t), {}, listId, text);
  await page.evaluate((id, t) => [...document.querySelectorAll(`#${id} li`)].find((li) => li.textContent === t).click(), listId, text);
}

// Press at the grasp centre and drag half the opening along the closing direction.
async function demonstrate(page, key, g) {
  await page.keyboard.press(key);
  const box = await (await page.$('#d-canvas')).boundingBox();
  const zoom = await page.evaluate(() => window.fgDemonstrate.zoom);
  const a = (g.angle * Math.PI) / 180;
  const x0 = box.x + g.x * zoom, y0 = box.y + g.y * zoom;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x0 + Math.cos(a) * (g.width / 2) * zoom, y0 - Math.sin(a) * (g.width / 2) * zoom, { steps: 4 });
  await page.mouse.up();
}

await withBrowser(program, ['--data', dataset, '--out', out], async (page, url) => {
  await page.goto(url + '#demonstrate');
  await clickEntry(page, 'd-entries', 'test1');
  await clickEntry(page, 'd-entries', 'task_000');
  const stems = ['s00', 's01'];
  const truth = {};
  for (const stem of stems) {
    truth[stem] = targetGrasps(path.join(dataset, 'test1', 'task_000', `${stem}_label.yaml`));
    await clickEntry(page, 'd-frames', stem);
    await page.waitForFunction((s) => window.fgDemonstrate.stem === s && window.fgDemonstrate.image, {}, stem);
    await demonstrate(page, '1', truth[stem][0]);
    await demonstrate(page, '2', truth[stem][1]);
    // The probe names the labelled object under the click.
    await page.waitForFunction((id) => document.getElementById('d-o2-object').value === id, { timeout: 10000 }, truth[stem][1].object);
  }
  await page.waitForFunction((id) => document.getElementById('d-o1-object').value === id, { timeout: 10000 }, truth.s01[0].object);
  const shots = await page.$$eval('#d-shots li', (lis) => lis.map((li) => li.textContent));
  expect(JSON.stringify(shots) === JSON.stringify(stems), `both frames are listed as demonstrated (${shots})`);
  // Undo takes back the last change, and the grasp is put back by dragging again.
  await page.keyboard.down('Control'); await page.keyboard.press('z'); await page.keyboard.up('Control');
  const afterUndo = await page.evaluate(() => window.fgDemonstrate.labels.s01.o2 === undefined);
  const shotsAfterUndo = await page.$$eval('#d-shots li', (lis) => lis.map((li) => li.textContent));
  expect(afterUndo && shotsAfterUndo[0] === 's00' && shotsAfterUndo[1] === 'incomplete: s01', `Ctrl+Z takes back o2 of s01 (${shotsAfterUndo})`);
  await demonstrate(page, '2', truth.s01[1]);
  await page.$eval('#d-name', (el) => { el.value = ''; });
  await page.type('#d-name', 'browser_support');
  await page.click('#d-save');
  await page.waitForSelector('#d-message.ok, #d-message.error', { timeout: 60000 });
  const message = await page.$eval('#d-message', (el) => el.textContent);
  expect(message.includes('saved browser_support'), 'the page reports the save: ' + message);
  const g = await page.evaluate(() => window.fgDemonstrate.labels.s00.o1);
  expect(Math.abs(g.x - truth.s00[0].x) < 1.5 && Math.abs(g.y - truth.s00[0].y) < 1.5, `o1 of s00 is where it was clicked (${g.x}, ${g.y})`);
  await screenshot(page, 'serve_demonstrate.png');
});

let report;
try {
  report = execFileSync(program, ['dataset', 'check', path.join(out, 'browser_support')], { encoding: 'utf8' });
} catch (e) {
  fail('fewgrasp dataset check refused the saved support set:\n' + e.stdout + e.stderr);
}
expect(/ok \(1 tasks?, 2 examples\)/.test(report), 'fewgrasp dataset check accepts it: ' + report.trim());
const label = fs.readFileSync(path.join(out, 'browser_support', 'test1', 'task_000', 's00_label.yaml'), 'utf8');
const truth = targetGrasps(path.join(dataset, 'test1', 'task_000', 's00_label.yaml'));
expect(label.includes(`id: ${truth[0].object}`) && label.includes(`id: ${truth[1].object}`), 'the labels name the dataset\'s objects');
