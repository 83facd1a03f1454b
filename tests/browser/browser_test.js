// The browser trainer and the animated SVG in a real browser: Debian's
// headless Chromium driven by npm's puppeteer-core (installed into the
// build tree by the fixture Npm.InstallPuppeteerCore). The script serves
// the files itself (a local HTTP server on an ephemeral port, started and
// stopped here) and refuses every request that is not to it.
//
//   node browser_test.js NPM_DIR CHROMIUM OUT_DIR trainer WEB_DIR
//   node browser_test.js NPM_DIR CHROMIUM OUT_DIR svg DROP.svg
//
// trainer: the page loads; over 20 s the model's time keeps the page's
// wall time within 2 % (and never falls behind by a frame's cap); a slip
// key held turns the ground track, a turn key the heading, and moves the
// predicted landing point; a screenshot goes to OUT_DIR/trainer.png.
// svg: chutedyn animate's SVG renders (an <svg> with a size), its SMIL clock
// runs, and two of its times draw differently; OUT_DIR/animate.png.
// Prints "FAIL: ..." for each failed check and "PASS" at the end.
'use strict';
const fs = require('fs');
const http = require('http');
const path = require('path');

const [npmDir, chromium, outDir, mode, target] = process.argv.slice(2);
const puppeteer = require(path.join(npmDir, 'node_modules', 'puppeteer-core'));

let failures = 0;
const fail = (why) => {
  failures += 1;
  console.log(`FAIL: ${why}`);
};
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

const types = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
};
// Serves the files of one folder (trainer) or one file (svg), nothing else.
function serve(root, single) {
  return http.createServer((req, res) => {
    const name = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (name === '/favicon.ico') {  // the browser's own question: no icon
      res.writeHead(204);
      res.end();
      return;
    }
    const file = single ? (name === '/animate.svg' ? single : null)
                        : path.join(root, path.normalize(name === '/' ? '/index.html' : name));
    if (file === null || (!single && !file.startsWith(root + path.sep)) || !fs.existsSync(file)) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
}

async function main() {
  fs.mkdirSync(outDir, { recursive: true });
  const server = mode === 'svg' ? serve(null, path.resolve(target)) : serve(path.resolve(target));
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--window-size=1000,800'],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1000, height: 800 });
    await page.setRequestInterception(true);
    page.on('request', (r) => {
      if (r.url().startsWith(origin + '/')) return r.continue();
      fail(`the page asked for ${r.url()}`);
      return r.abort();
    });
    page.on('pageerror', (e) => fail(`page error: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') fail(`console error: ${m.text()}`);
    });
    if (mode === 'trainer') await trainer(page, origin);
    else await svg(page, origin);
  } finally {
    await browser.close();
    server.close();
  }
}

async function trainer(page, origin) {
  await page.goto(`${origin}/index.html`);
  await page.waitForFunction(() => window.trainer && window.trainer.ready, { timeout: 30000 });
  await sleep(1000);
  // The model's time against the page's clock over the whole test below
  // (about 11 s: 2 s flying straight, then the keys).
  const clock = () => page.evaluate(() => ({
    sim: window.trainer.simTime(), wall: performance.now() / 1000, lags: window.trainer.lags,
    failed: window.trainer.failed,
  }));
  const a = await clock();
  await sleep(2000);

  // View indices (web_trainer.cpp): 9 psi, 16/17 Earth velocity north/east, 25 landing east.
  const state = () => page.evaluate(() => window.trainer.state());
  const trackDeg = (v) => (Math.atan2(v[17], v[16]) * 180) / Math.PI;
  const before = await state();
  await page.keyboard.down('ArrowRight');
  await sleep(5000);
  const slipping = await state();
  await page.keyboard.up('ArrowRight');
  const turnTrack = trackDeg(slipping) - trackDeg(before);
  const landingMove = slipping[25] - before[25];
  console.log(`slip key: track ${trackDeg(before).toFixed(1)} -> ${trackDeg(slipping).toFixed(1)} deg, predicted landing ${landingMove.toFixed(1)} m further east`);
  if (!(turnTrack >= 10)) fail(`the slip key turned the track by ${turnTrack} deg, not 10 or more`);
  if (!(landingMove >= 20)) fail(`the predicted landing moved ${landingMove} m east, not 20 or more`);
  await sleep(1000);
  const straight = await state();
  await page.keyboard.down('KeyD');
  await sleep(3000);
  const turned = await state();
  await page.keyboard.up('KeyD');
  let dpsi = ((turned[9] - straight[9]) * 180) / Math.PI;
  dpsi = ((dpsi + 540) % 360) - 180;
  console.log(`turn key: heading changed by ${dpsi.toFixed(1)} deg in 3 s`);
  if (!(Math.abs(dpsi) >= 20)) fail(`the turn key changed the heading by ${dpsi} deg, not 20 or more`);
  const height = turned[19];
  if (!(height > 0 && height < 600)) fail(`height ${height} m`);
  const b = await clock();
  const ratio = (b.sim - a.sim) / (b.wall - a.wall);
  console.log(`simulated ${(b.sim - a.sim).toFixed(3)} s in ${(b.wall - a.wall).toFixed(3)} s of wall time: ratio ${ratio.toFixed(4)}, lags ${b.lags}`);
  if (!(b.wall - a.wall >= 10)) fail(`the real-time window was ${b.wall - a.wall} s, not 10 or more`);
  if (!(Math.abs(ratio - 1) <= 0.02)) fail(`simulated time / wall time ${ratio}, not within 2 %`);
  if (b.lags !== 0) fail(`${b.lags} frames fell more than 1 s behind`);
  if (b.failed !== 0) fail(`a step failed: status ${b.failed}`);
  await page.screenshot({ path: path.join(outDir, 'trainer.png') });
}

async function svg(page, origin) {
  await page.goto(`${origin}/animate.svg`);
  const info = await page.evaluate(() => {
    const root = document.documentElement;
    const box = root.getBoundingClientRect();
    return {
      tag: root.tagName,
      width: box.width,
      height: box.height,
      animations: document.querySelectorAll('animate, animateTransform, animateMotion, set').length,
      clock: typeof root.getCurrentTime === 'function' ? root.getCurrentTime() : -1,
    };
  });
  console.log(`svg: <${info.tag}> ${info.width} x ${info.height}, ${info.animations} animations`);
  if (info.tag !== 'svg' || !(info.width > 0 && info.height > 0)) fail('no <svg> with a size');
  if (!(info.animations > 0)) fail('no SMIL animation');
  await sleep(1500);
  const later = await page.evaluate(() => document.documentElement.getCurrentTime());
  if (!(later > info.clock + 1)) fail(`the SMIL clock went from ${info.clock} to ${later} s in 1.5 s`);
  // Two times of the animation draw differently.
  const at = async (t) => {
    await page.evaluate((s) => {
      const root = document.documentElement;
      root.pauseAnimations();
      root.setCurrentTime(s);
    }, t);
    await sleep(200);
    return page.screenshot({ encoding: 'base64' });
  };
  const first = await at(0);
  const middle = await at(5);
  if (first === middle) fail('the SVG draws the same at 0 s and at 5 s');
  await page.screenshot({ path: path.join(outDir, 'animate.png') });
}

main()
  .then(() => {
    if (failures === 0) console.log('PASS');
    process.exit(failures === 0 ? 0 : 1);
  })
  .catch((e) => {
    console.log(`FAIL: ${e.stack || e}`);
    process.exit(1);
  });
