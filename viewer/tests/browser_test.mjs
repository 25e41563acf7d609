// The viewer page in a real browser: headless Chromium (Debian's) driven by playwright-core.
//   node browser_test.mjs PAGE.html SCREENSHOT_PREFIX
// Checks: no console errors, the robot is drawn (the canvas is not blank), frames at slider 0
// and 0.5 differ, the slider moves the robot, Play advances it. Exit 77 (skipped) only when
// Chromium cannot start.
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';

const [page_file, screenshot_prefix] = process.argv.slice(2);
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const flags = ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  '--disable-quic'];

function fail(message) {
  console.error('FAIL: ' + message);
  process.exit(1);
}

let browser;
try {
  browser = await chromium.launch({ executablePath, args: flags, headless: true });
} catch (error) {
  console.log(`SKIP: Chromium (${executablePath}) cannot start: ${error.message.split('\n')[0]}`);
  process.exit(77);
}

/** In the page: the WebGL canvas's share of pixels unlike its corner, and its pixels' sum. */
const canvasStatistics = () => {
  const source = document.querySelector('#view canvas');
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const g = copy.getContext('2d');
  g.drawImage(source, 0, 0);
  const pixels = g.getImageData(0, 0, copy.width, copy.height).data;
  let unlike = 0;
  for (let k = 0; k < pixels.length; k += 4) {
    if (Math.abs(pixels[k] - pixels[0]) + Math.abs(pixels[k + 1] - pixels[1]) + Math.abs(pixels[k + 2] - pixels[2]) > 30) ++unlike;
  }
  return { unlike: unlike / (pixels.length / 4), pixels: Array.from(pixels.filter((_, k) => k % 97 === 0)) };
};

async function showSlider(page, value) {
  await page.$eval('#slider', (slider, v) => {
    slider.value = String(v);
    slider.dispatchEvent(new Event('input'));
  }, value);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

try {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('request', (request) => {
    if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) errors.push('network request: ' + request.url());
  });
  await page.goto(pathToFileURL(page_file).href);
  await page.waitForFunction(() => window.varplanView !== undefined, null, { timeout: 30000 });

  await showSlider(page, 0);
  const first = await page.evaluate(canvasStatistics);
  const tip0 = await page.evaluate(() => window.varplanView.tipPosition());
  await page.screenshot({ path: screenshot_prefix + '-start.png' });
  await showSlider(page, 500);
  const middle = await page.evaluate(canvasStatistics);
  const tip1 = await page.evaluate(() => window.varplanView.tipPosition());
  await page.screenshot({ path: screenshot_prefix + '-middle.png' });

  if (first.unlike < 0.01) fail(`the canvas is blank (${(100 * first.unlike).toFixed(2)} % drawn)`);
  const changed = first.pixels.filter((v, k) => v !== middle.pixels[k]).length;
  if (changed === 0) fail('the frames at slider 0 and 0.5 are the same picture');
  const moved = Math.hypot(tip1[0] - tip0[0], tip1[1] - tip0[1], tip1[2] - tip0[2]);
  if (!(moved > 1e-6)) fail('the slider did not move the robot');

  const before = await page.evaluate(() => window.varplanView.frame());
  await page.click('#play');
  await page.waitForTimeout(700);
  const after = await page.evaluate(() => window.varplanView.frame());
  if (after === before) fail('Play did not advance the robot');
  if (errors.length > 0) fail('console errors:\n  ' + errors.join('\n  '));
  console.log(`ok: ${(100 * first.unlike).toFixed(1)} % of the canvas drawn, ${changed} sampled pixels differ ` +
              `between slider 0 and 0.5, the tip moved ${moved.toPrecision(3)}, Play went from frame ${before} to ${after}`);
} finally {
  await browser.close();
}
