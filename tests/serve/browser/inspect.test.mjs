// The Inspect page in headless Chromium: adapt IGML-P on a dataset task's support set (test1/task_000
// of the tiny dataset), predict on one of its queries, and the overlay images and decoded grasps appear; then IGML-PN beside it.
import fs from 'node:fs';
import path from 'node:path';
import { expect, here, screenshot, withBrowser } from './harness.mjs';

const [program, dataset, out] = process.argv.slice(2);
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });

await withBrowser(program, ['--data', dataset, '--out', out, '--policies', path.join(here, 'policies.yaml'), '--planner', 'ompl_ur5'], async (page, url) => {
  await page.goto(url + '#inspect');
  await page.waitForFunction(() => document.querySelectorAll('#i-policy option').length === 2);
  await page.select('#i-support-root', '0');
  await page.select('#i-query-root', '0');
  await page.type('#i-support-task', 'test1/task_000');
  expect(await page.$eval('#page-demonstrate', (el) => el.offsetParent === null), 'the Demonstrate page is hidden');
  await page.type('#i-query-path', 'test1/task_000');
  await page.keyboard.press('Tab');  // change event: the query's frames are listed
  await page.waitForFunction(() => [...document.querySelectorAll('#i-query-stem option')].some((o) => o.textContent === 'q00'));
  await page.select('#i-query-stem', 'q00');
  for (const [i, policy] of ['IGML-P', 'IGML-PN'].entries()) {
    await page.select('#i-policy', policy);
    await page.click('#i-run');
    await page.waitForFunction((n) => document.querySelectorAll('#i-results .card').length === n ||
                                       document.getElementById('i-message').classList.contains('error'), { timeout: 240000 }, i + 1);
    const message = await page.$eval('#i-message', (el) => el.textContent);
    expect(!message.startsWith('inspect') && (await page.$$('#i-results .card')).length === i + 1, `${policy} gives a result card (${message})`);
  }
  // The overlay is a decoded image of the query's size, showing the o1 confidence map.
  const img = await page.waitForFunction(() => {
    const im = document.querySelector('#i-results .card img.overlay');
    return im && im.complete && im.naturalWidth > 0 ? [im.naturalWidth, im.naturalHeight, im.src.slice(0, 22)] : null;
  });
  const [w, h, src] = await img.jsonValue();
  expect(w === 448 && h === 448 && src === 'data:image/png;base64,', `the overlay image appears (${w}x${h})`);
  const titles = await page.$$eval('#i-results .card h3', (hs) => hs.map((x) => x.textContent));
  expect(titles.join(',') === 'IGML-P,IGML-PN', 'the two policies stand side by side: ' + titles);
  const rows = await page.$$eval('#i-results .card:first-child table tr', (trs) => trs.length - 1);
  expect(rows >= 2, `IGML-P's decoded grasps are listed (${rows})`);
  // Switching the view shows another picture.
  const before = await page.$eval('#i-results .card img.overlay', (im) => im.src);
  await page.evaluate(() => [...document.querySelectorAll('#i-results .card:first-child .views button')].find((b) => b.textContent === 'grasps').click());
  const after = await page.$eval('#i-results .card img.overlay', (im) => im.src);
  expect(before !== after, 'the grasps view replaces the confidence view');
  // The planned UR5 approach to the best grasp: a line saying how it went, and its picture.
  const approach = await page.$eval('#i-results .card:first-child .approach', (el) => el.textContent);
  expect(/UR5 approach to o[12]: (success \(.*descend.*\)|[^:]+: .+)/.test(approach), 'the approach is reported: ' + approach);
  const views = await page.$$eval('#i-results .card:first-child .views button', (bs) => bs.map((b) => b.textContent));
  expect(views.includes('approach'), 'the approach can be shown over the scene');
  await page.evaluate(() => [...document.querySelectorAll('#i-results .card:first-child .views button')].find((b) => b.textContent === 'approach').click());
  await screenshot(page, 'serve_inspect.png');
});
