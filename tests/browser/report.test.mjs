// Opens an HTML report from disk in Debian's chromium (no network) and checks
// it as a reader would meet it: no console error, page error or request other
// than file:/data:, every expected section present, every chart drawn by
// uPlot, synced cursors, a working frame player and a screenshot that is not
// blank.
//
//   REPORT_HTML=out/paper/report.html EXPECT_SECTIONS=summary,table-4 \
//   MIN_CHARTS=10 SCREENSHOT=/tmp/report.png node --test tests/browser/report.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pathToFileURL } from 'node:url';
import { writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';

const reportPath = process.env.REPORT_HTML;
const expectedSections = (process.env.EXPECT_SECTIONS || '').split(',').filter(Boolean);
const minCharts = Number(process.env.MIN_CHARTS || '1');
const minPlayers = Number(process.env.MIN_PLAYERS || '0');

test('report opens offline and renders every section and chart', async () => {
  assert.ok(reportPath, 'set REPORT_HTML to the report to open');
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--disable-gpu'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('request', (r) => {
      const url = r.url();
      if (!url.startsWith('file:') && !url.startsWith('data:')) problems.push(`request: ${url}`);
    });
    await page.goto(pathToFileURL(reportPath).href, { waitUntil: 'load' });
    await page.waitForSelector('body[data-report-ready="true"]', { timeout: 30000 });

    for (const id of expectedSections) {
      const n = await page.locator(`section[data-section="${id}"]`).count();
      assert.equal(n, 1, `section ${id}`);
    }
    // The contents links all lead somewhere.
    const deadLinks = await page.$$eval('nav#toc a', (as) =>
      as.filter((a) => !document.getElementById(a.getAttribute('href').slice(1))).map((a) => a.href));
    assert.deepEqual(deadLinks, []);

    const charts = await page.$$eval('.chart[data-chart]', (els) => els.map((e) => ({
      id: e.dataset.chart,
      drawn: !!e.querySelector('.uplot canvas') && e.dataset.rendered === 'true',
      legend: e.querySelectorAll('.u-legend .u-series').length,
      axes: e.querySelectorAll('.u-axis').length,
    })));
    // uPlot draws axis labels on the canvas: check the labels it was given.
    const labels = await page.evaluate(() => {
      const data = JSON.parse(document.getElementById('report-data').textContent);
      return Object.fromEntries(Object.entries(data.charts).map(([id, c]) => [id, [c.x_label, c.y_label]]));
    });
    assert.ok(charts.length >= minCharts, `${charts.length} charts, expected at least ${minCharts}`);
    for (const c of charts) {
      assert.ok(c.drawn, `chart ${c.id} not drawn`);
      assert.ok(c.legend >= 2, `chart ${c.id} has no legend`);
      assert.equal(c.axes, 2, `chart ${c.id} axes`);
      assert.ok(labels[c.id].every((l) => l && l.length > 0), `chart ${c.id} axis labels`);
    }

    // Hover one time chart: a chart of the same sync group moves its cursor too.
    const pair = await page.evaluate(() => {
      const data = JSON.parse(document.getElementById('report-data').textContent);
      const groups = {};
      for (const [id, c] of Object.entries(data.charts)) if (c.sync) (groups[c.sync] ||= []).push(id);
      const g = Object.values(groups).find((ids) => ids.length >= 2);
      return g ? g.slice(0, 2) : null;
    });
    if (pair) {
      const over = page.locator(`#${pair[0]} .u-over`);
      await over.scrollIntoViewIfNeeded();
      const box = await over.boundingBox();
      await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.5);
      const other = await page.$eval(`#${pair[1]} .u-cursor-x`, (el) => ({
        hidden: el.classList.contains('u-off'), style: el.getAttribute('style') || '' }));
      assert.ok(!other.hidden && other.style.includes('translate'), `cursor not synced to ${pair[1]}`);
    }

    const players = await page.locator('.player[data-player]').count();
    assert.ok(players >= minPlayers, `${players} players, expected at least ${minPlayers}`);
    if (players > 0) {
      const player = page.locator('.player[data-player]').first();
      await player.scrollIntoViewIfNeeded();
      const label = player.locator('.frame-label');
      const first = await label.textContent();
      await player.locator('.scrub').fill('2');
      assert.notEqual(await label.textContent(), first, 'scrubbing does not change the frame');
      await player.locator('.play').click();
      assert.equal(await player.locator('.play').textContent(), 'Pause');
      await page.waitForFunction((el) => !el.textContent.startsWith('frame 3 '), await label.elementHandle());
      await player.locator('.play').click();
      assert.equal(await player.locator('.play').textContent(), 'Play');
      const broken = await page.$$eval('img', (imgs) => imgs.filter((i) => !(i.complete && i.naturalWidth > 0)).length);
      assert.equal(broken, 0, 'images that did not load');
    }

    await page.evaluate(() => window.scrollTo(0, 0));
    const shot = await page.screenshot({ fullPage: false });
    if (process.env.SCREENSHOT) writeFileSync(process.env.SCREENSHOT, shot);
    // Not blank: count the distinct colours of the screenshot in a fresh page.
    const shotPage = await browser.newPage();
    const colours = await shotPage.evaluate(async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const px = g.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set();
      for (let i = 0; i < px.length; i += 4 * 7) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
      return seen.size;
    }, shot.toString('base64'));
    assert.ok(colours > 20, `screenshot looks blank (${colours} colours)`);

    assert.deepEqual(problems, []);
  } finally {
    await browser.close();
  }
});
