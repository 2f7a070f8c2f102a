// Opens an HTML report in Debian's chromium (no network, software WebGL) as
// a reader meets it: report.html copied ALONE into an empty folder. Fails on
// any console error, page error, failed or outside request, dialog or broken
// image; checks every expected section, every chart (drawn, legend, axes,
// PNG and CSV export), synced cursors, the frame players (synced both ways
// with the charts, speed labelled), the 3-D views (drawn, moving with the
// time), the layout at 390 and 1440 px, and the print-to-PDF.
//
//   REPORT_HTML=out/paper/report.html EXPECT_SECTIONS=summary,table-4 MIN_CHARTS=10 \
//   MIN_PLAYERS=3 MIN_VIEWS=3 SCREENSHOT=/tmp/report.png node --test tests/browser/report.test.mjs
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { pathToFileURL } from 'node:url';
import { readFileSync, writeFileSync } from 'node:fs';
import { copyAlone, launch, pixelDifference, pixelStats, watch } from './browser.mjs';

const reportPath = process.env.REPORT_HTML;
const expectedSections = (process.env.EXPECT_SECTIONS || '').split(',').filter(Boolean);
const minCharts = Number(process.env.MIN_CHARTS || '1');
const minPlayers = Number(process.env.MIN_PLAYERS || '0');
const minViews = Number(process.env.MIN_VIEWS || '0');
const maxHeight = Number(process.env.MAX_HEIGHT || '0');  // px at 1440 px wide; 0: no limit

let browser, url, desktop, openedHeight;
before(async () => {
  assert.ok(reportPath, 'set REPORT_HTML to the report to open');
  url = pathToFileURL(copyAlone(reportPath)).href;
  browser = await launch();
  desktop = await open(1440);  // shared by the tests below but the narrow layout
  // the page's height as a reader opens it (before any test opens a block)
  openedHeight = await desktop.page.evaluate(() => document.documentElement.scrollHeight);
});
after(async () => { await browser?.close(); });

async function open(width, height = 1000) {
  const context = await browser.newContext({ viewport: { width, height }, acceptDownloads: true });
  const page = await context.newPage();
  const problems = watch(page, url);
  const start = Date.now();
  // The load event of a self-contained page of several MB: generous, as the
  // test machines are shared (the time to ready is measured and printed).
  await page.goto(url, { waitUntil: 'load', timeout: 180000 });
  await page.waitForSelector('body[data-report-ready="true"]', { timeout: 60000 });
  // measured, not asserted (timings depend on the machine's load): docs/performance.md
  console.log(`ready in ${Date.now() - start} ms at ${width} px`);
  return { page, problems, context };
}

const reportData = (page) => page.evaluate(() => JSON.parse(document.getElementById('report-data').textContent));

// Time charts of a sync group, and the first player / view of that group.
function groupOf(data, sync) {
  return Object.entries(data.charts).filter(([, c]) => c.sync === sync).map(([id]) => id);
}

// Opens the collapsed blocks around an element, as a reader would to see it.
async function reveal(page, selector) {
  await page.$eval(selector, (el) => {
    for (let d = el.closest('details'); d; d = d.parentElement && d.parentElement.closest('details')) d.open = true;
  });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

// Hovers a chart at a fraction of its width; returns the time under the cursor.
async function hover(page, chartId, fraction) {
  await reveal(page, `#${chartId}`);
  const over = page.locator(`#${chartId} .u-over`);
  await over.scrollIntoViewIfNeeded();
  const box = await over.boundingBox();
  await page.mouse.move(box.x + box.width * fraction, box.y + box.height * 0.5);
  return Number(await page.locator(`#${chartId} .u-legend .u-series`).first().locator('.u-value').textContent());
}

test('the report alone opens clean: sections, contents, charts, images', async () => {
  const { page, problems } = desktop;
  for (const id of expectedSections)
    assert.equal(await page.locator(`section[data-section="${id}"]`).count(), 1, `section ${id}`);
  const deadLinks = await page.$$eval('nav#toc a', (as) =>
    as.filter((a) => !document.getElementById(a.getAttribute('href').slice(1))).map((a) => a.href));
  assert.deepEqual(deadLinks, []);

  const charts = await page.$$eval('.chart[data-chart]', (els) => els.map((e) => ({
    id: e.dataset.chart,
    drawn: !!e.querySelector('.uplot canvas') && e.dataset.rendered === 'true',
    legend: e.querySelectorAll('.u-legend .u-series').length,
    axes: e.querySelectorAll('.u-axis').length,
    title: e.querySelector('.u-title')?.textContent || '',
    section: e.closest('main > section')?.id || '',
  })));
  const data = await reportData(page);
  assert.ok(charts.length >= minCharts, `${charts.length} charts, expected at least ${minCharts}`);
  for (const c of charts) {
    assert.ok(c.drawn, `chart ${c.id} not drawn`);
    assert.ok(c.legend >= 2, `chart ${c.id} has no legend`);
    assert.equal(c.axes, 2, `chart ${c.id} axes`);
    assert.ok([data.charts[c.id].x_label, data.charts[c.id].y_label].every((l) => l && l.length > 0), `chart ${c.id} axis labels`);
    assert.ok(c.title.length > 0, `chart ${c.id} has no title`);
  }
  // Charts of one structure must say in their titles how they differ.
  const titles = charts.map((c) => `${c.section}: ${c.title}`);
  const repeated = titles.filter((t, i) => titles.indexOf(t) !== i);
  assert.deepEqual(repeated, [], 'charts with the same title');

  // Colours: within a chart, series of one group (ours and the paper's value
  // of one node) share a colour and every other pair differs.
  const strokes = await page.$$eval('.chart[data-chart]', (els) => els.map((e) => [e.dataset.chart,
    [...e.querySelectorAll('.u-legend .u-series')].slice(1).map((r) => getComputedStyle(r.querySelector('.u-marker')).borderColor)]));
  for (const [id, colours] of strokes) {
    const series = data.charts[id].series;
    assert.equal(colours.length, series.length, `chart ${id}: legend rows`);
    for (let i = 0; i < series.length; ++i)
      for (let j = i + 1; j < series.length; ++j) {
        if (series[i].color || series[j].color) continue;  // colours the builder chose itself
        const together = series[i].group && series[i].group === series[j].group;
        assert.equal(colours[i] === colours[j], !!together,
          `chart ${id}: "${series[i].label}" and "${series[j].label}" ${together ? 'differ' : 'share a colour'}`);
      }
  }

  // Hover one time chart: another chart of the group moves its cursor too.
  const group = Object.values(Object.entries(data.charts).reduce((g, [id, c]) => {
    if (c.sync) (g[c.sync] ||= []).push(id);
    return g;
  }, {})).find((ids) => ids.length >= 2);
  if (group) {
    await hover(page, group[0], 0.6);
    const other = await page.$eval(`#${group[1]} .u-cursor-x`, (el) => ({
      hidden: el.classList.contains('u-off'), style: el.getAttribute('style') || '' }));
    assert.ok(!other.hidden && other.style.includes('translate'), `cursor not synced to ${group[1]}`);
  }

  // Every image decoded (embedded frames, pictures), including each player's.
  await page.evaluate(async () => { await Promise.all([...document.images].map((i) => i.decode().catch(() => {}))); });
  const broken = await page.$$eval('img', (imgs) => imgs.filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.alt));
  assert.deepEqual(broken, [], 'images that did not load');

  await page.evaluate(() => window.scrollTo(0, 0));
  const shot = await page.screenshot({ fullPage: false });
  if (process.env.SCREENSHOT) writeFileSync(process.env.SCREENSHOT, shot);
  assert.ok((await pixelStats(browser, shot)).colours > 20, 'screenshot looks blank');
  assert.deepEqual(problems, []);
});

test('short enough, every table downloadable as CSV, skip link and header scope', async () => {
  const { page, problems } = desktop;
  console.log(`page height at 1440 px: ${openedHeight} px`);
  if (maxHeight > 0) assert.ok(openedHeight <= maxHeight, `the page is ${openedHeight} px tall at 1440 px, over ${maxHeight}`);
  // the skip link is the first stop of the keyboard and leads to the report
  const skip = await page.evaluate(() => {
    const a = document.querySelector('a.skip-link');
    return a && { first: document.body.querySelector('a, button, input, select, summary') === a,
      target: !!document.getElementById(a.getAttribute('href').slice(1)) };
  });
  assert.deepEqual(skip, { first: true, target: true }, 'skip link');
  const unscoped = await page.$$eval('th', (ths) => ths.filter((t) => !['col', 'colgroup', 'row'].includes(t.getAttribute('scope'))).length);
  assert.equal(unscoped, 0, 'header cells without scope');
  const tables = await page.$$eval('table:not(.u-legend)', (ts) => ts.map((t) => ({
    id: t.id, rows: t.querySelectorAll('tr').length,
    button: !!t.closest('.table-wrap')?.querySelector('.export-table-csv'),
    // the first row as the CSV holds it: a spanning cell followed by empty ones
    first: [...t.querySelector('tr').querySelectorAll('th, td')].flatMap((c) =>
      [c.textContent.trim()].concat(Array(Math.max(0, c.colSpan - 1)).fill(''))) })));
  assert.ok(tables.length > 0, 'no tables');
  assert.deepEqual(tables.filter((t) => !t.button).map((t) => t.id), [], 'tables without a CSV download');
  const named = tables.filter((t) => t.id);
  for (const t of [named[0], named[named.length - 1]]) {
    await reveal(page, `table#${t.id}`);
    const box = page.locator('.table-wrap').filter({ has: page.locator(`table#${t.id}`) });
    await box.scrollIntoViewIfNeeded();
    const [csv] = await Promise.all([page.waitForEvent('download'), box.locator('.export-table-csv').click()]);
    assert.match(csv.suggestedFilename(), /\.csv$/);
    const lines = readFileSync(await csv.path(), 'utf8').trimEnd().split('\n');
    assert.equal(lines.length, t.rows, `CSV rows of table ${t.id}`);
    const quoted = (v) => (/[",\n]/.test(v) ? `"${v.replace(/"/g, '""')}"` : v);
    assert.equal(lines[0], t.first.map(quoted).join(','), `CSV header of ${t.id}`);
  }
  assert.deepEqual(problems, []);
});

test('charts export as PNG and their data as CSV', async () => {
  const { page, problems } = desktop;
  const data = await reportData(page);
  const ids = Object.keys(data.charts);
  for (const id of [ids[0], ids[ids.length - 1]]) {
    const spec = data.charts[id];
    await reveal(page, `#${id}`);
    const box = page.locator(`.chart-box:has(#${id})`);
    await box.scrollIntoViewIfNeeded();
    const [png] = await Promise.all([page.waitForEvent('download'), box.locator('.export-png').click()]);
    assert.match(png.suggestedFilename(), /\.png$/);
    const bytes = readFileSync(await png.path());
    assert.deepEqual([...bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'not a PNG');
    const stats = await pixelStats(browser, bytes);
    assert.ok(stats.width >= 200 && stats.colours > 5, `exported PNG of ${id} looks empty`);
    const [csv] = await Promise.all([page.waitForEvent('download'), box.locator('.export-csv').click()]);
    assert.match(csv.suggestedFilename(), /\.csv$/);
    const lines = readFileSync(await csv.path(), 'utf8').trimEnd().split('\n');
    assert.equal(lines.length, spec.x.length + 1, `CSV rows of ${id}`);
    assert.ok(lines[0].startsWith(spec.x_label.includes(',') ? `"${spec.x_label}"` : spec.x_label), `CSV header of ${id}`);
    const row = lines[1].split(',');
    assert.equal(Number(row[0]), spec.x[0]);
    assert.equal(row.length, spec.series.length + 1);
  }
  assert.deepEqual(problems, []);
});

test('players: frame rate, speed label, synced both ways with the charts', async () => {
  const { page, problems } = desktop;
  const data = await reportData(page);
  const players = Object.keys(data.players);
  assert.ok(players.length >= minPlayers, `${players.length} players, expected at least ${minPlayers}`);
  for (const id of players) {
    const p = data.players[id];
    await reveal(page, `#${id}`);
    const player = page.locator(`#${id}`);
    await player.scrollIntoViewIfNeeded();
    assert.equal(await player.getAttribute('data-ready'), 'true');
    assert.equal(await player.locator('.speed-label').textContent(), '1\u00d7 real time');
    await player.locator('.speed-select').selectOption('2');
    assert.equal(await player.locator('.speed-label').textContent(), '2\u00d7 real time');
    await player.locator('.speed-select').selectOption('1');
    // play runs, pause stops
    await player.locator('.play').click();
    assert.equal(await player.locator('.play').textContent(), 'Pause');
    await page.waitForFunction((el) => el.dataset.frame !== '0', await player.elementHandle());
    await player.locator('.play').click();
    assert.equal(await player.locator('.play').textContent(), 'Play');

    const charts = groupOf(data, p.sync);
    if (!charts.length) continue;
    // chart -> player: the frame nearest the cursor's time
    const t = await hover(page, charts[0], 0.7);
    await page.mouse.move(0, 0);  // off the chart: its cursor hides, the player stays
    const frame = Number(await player.getAttribute('data-frame'));
    const nearest = p.times.reduce((b, x, i) => (Math.abs(x - t) < Math.abs(p.times[b] - t) ? i : b), 0);
    assert.equal(frame, nearest, `player ${id} at frame ${frame}, the chart's cursor at t = ${t}`);
    // player -> chart: scrubbing moves the chart's cursor to the frame's time
    const k = Math.floor(p.times.length / 3);
    await player.locator('.scrub').fill(String(k));
    const shown = Number(await page.locator(`#${charts[0]} .u-legend .u-series`).first().locator('.u-value').textContent());
    const spec = data.charts[charts[0]];
    const dt = spec.x[1] - spec.x[0];
    assert.ok(Math.abs(shown - p.times[k]) <= dt / 2 + 1e-9, `chart cursor at ${shown}, player at ${p.times[k]}`);
  }
  assert.deepEqual(problems, []);
});

test('3-D views: the structure is drawn and moves with the time cursor', async () => {
  const { page, problems } = desktop;
  const data = await reportData(page);
  const views = Object.keys(data.views || {});
  assert.ok(views.length >= minViews, `${views.length} 3-D views, expected at least ${minViews}`);
  for (const id of views) {
    const v = data.views[id];
    const view = page.locator(`#${id}`);
    await view.scrollIntoViewIfNeeded();
    // built when it comes near the screen
    await page.waitForFunction((el) => !!el.dataset.ready, await view.elementHandle(), { timeout: 60000 });
    assert.equal(await view.getAttribute('data-ready'), 'true', `view ${id} not drawn (no WebGL?)`);
    const canvas = view.locator('.view3d-canvas');
    // the case that moves most: the uncontrolled one when there is one
    const index = Math.max(0, v.cases.findIndex((c) => /^Uncontrolled/.test(c.title)));
    await view.locator('.view3d-case').selectOption(String(index));
    await view.locator('.scrub').fill('0');
    const first = await canvas.screenshot();
    const stats = await pixelStats(browser, first, [255, 255, 255], v.colormap);
    assert.ok(stats.foreground > 0.005 * stats.pixels, `view ${id}: structure not drawn (${stats.foreground} px)`);
    // framed at the default camera: nothing cut at an edge, and it fills the width or the height
    const drawn = stats.box;
    assert.ok(drawn.left > 2 && drawn.top > 2 && drawn.right < stats.width - 3 && drawn.bottom < stats.height - 3,
      `view ${id}: the structure touches the canvas edge (${JSON.stringify(drawn)} in ${stats.width}x${stats.height})`);
    assert.ok(drawn.right - drawn.left > 0.75 * stats.width || drawn.bottom - drawn.top > 0.75 * stats.height,
      `view ${id}: the structure fills neither the width nor the height (${JSON.stringify(drawn)})`);
    // cables in the frames' colormap: pixels of the colormap's colours
    assert.ok(stats.matching > 0.0005 * stats.pixels, `view ${id}: no cable in the colormap's colours (${stats.matching} px)`);
    // the time follows the charts' cursor
    const charts = groupOf(data, v.sync);
    if (charts.length) {
      await hover(page, charts[0], 0.5);
      await page.mouse.move(0, 0);
    } else {
      await view.locator('.scrub').fill(String(Math.floor(v.cases[index].frames / 2)));
    }
    const frame = Number(await view.getAttribute('data-frame'));
    assert.ok(frame > 0, `view ${id} did not follow the cursor`);
    await view.scrollIntoViewIfNeeded();
    const moved = await canvas.screenshot();
    const changed = await pixelDifference(browser, first, moved);
    assert.ok(changed > 0.001 * stats.pixels, `view ${id}: nothing moved between frame 0 and ${frame} (${changed} px)`);
    // orbit: dragging turns the view
    const box = await canvas.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 5 });
    await page.mouse.up();
    const turned = await canvas.screenshot();
    assert.ok(await pixelDifference(browser, moved, turned) > 0.001 * stats.pixels, `view ${id}: dragging does not orbit`);
    // side by side: a second run drawn beside the first
    if (v.cases.length > 1) {
      await view.locator('.view3d-reset').click();
      const alone = await pixelStats(browser, await canvas.screenshot());
      await view.locator('.view3d-beside').selectOption(String(index === 0 ? 1 : 0));
      const two = await pixelStats(browser, await canvas.screenshot());
      assert.ok(two.foreground > 1.3 * alone.foreground * (1.25 / 1.875) ** 2,
        `view ${id}: no second structure beside the first (${alone.foreground} -> ${two.foreground} px)`);
      // each copy named by its run, over the canvas, the first to the left of the second
      const labels = await view.locator('.view3d-copy-label').evaluateAll((ls) => ls.map((l) => ({
        text: l.textContent, hidden: l.hidden, box: l.getBoundingClientRect().toJSON() })));
      const area = await canvas.boundingBox();
      assert.deepEqual(labels.map((l) => [l.text, l.hidden]),
        [[v.cases[index].title, false], [v.cases[index === 0 ? 1 : 0].title, false]], `view ${id}: copy labels`);
      for (const l of labels)
        assert.ok(l.box.x + l.box.width / 2 >= area.x && l.box.x + l.box.width / 2 <= area.x + area.width &&
          l.box.y >= area.y - 2 && l.box.y <= area.y + area.height, `view ${id}: label "${l.text}" off the canvas`);
      assert.ok(labels[0].box.x + labels[0].box.width / 2 !== labels[1].box.x + labels[1].box.width / 2 ||
        labels[0].box.y !== labels[1].box.y, `view ${id}: both labels at one place`);
      await view.locator('.view3d-beside').selectOption('-1');
      assert.ok(await view.locator('.view3d-copy-label').evaluateAll((ls) => ls.every((l) => l.hidden)),
        `view ${id}: copy labels left after beside mode`);
    }
  }
  assert.deepEqual(problems, []);
});

for (const width of [390, 1440]) {
  test(`layout at ${width} px: no horizontal overflow, header clear of the contents`, async () => {
    const { page, problems, context } = width === 1440 ? desktop : await open(width, 900);
    await page.evaluate(() => window.scrollTo(0, 0));
    // let resize observers and the charts' resize settle
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    const overflow = await page.evaluate(() => {
      const vw = window.innerWidth;
      const clipped = (el) => {
        for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
          const o = getComputedStyle(p).overflowX;
          if (o === 'auto' || o === 'scroll' || o === 'hidden') return true;
        }
        return false;
      };
      const wide = [];
      for (const el of document.body.querySelectorAll('*')) {
        const r = el.getBoundingClientRect();
        if (r.width === 0 || clipped(el)) continue;
        if (r.right > vw + 0.5 || r.left < -0.5) wide.push(`${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}.${el.className} ${Math.round(r.left)}..${Math.round(r.right)}`);
      }
      return { scrollWidth: document.documentElement.scrollWidth, innerWidth: vw, wide: wide.slice(0, 10) };
    });
    assert.deepEqual(overflow.wide, [], `elements past the viewport (page ${overflow.scrollWidth} px wide)`);
    assert.ok(overflow.scrollWidth <= overflow.innerWidth, `page is ${overflow.scrollWidth} px wide at ${overflow.innerWidth}`);
    const boxes = await page.evaluate(() => {
      const rect = (el) => { const r = el.getBoundingClientRect(); return { l: r.left, r: r.right, t: r.top, b: r.bottom }; };
      return { toc: rect(document.querySelector('nav#toc')),
        header: [...document.querySelectorAll('header, header *')].map(rect) };
    });
    for (const h of boxes.header) {
      const overlap = h.l < boxes.toc.r && boxes.toc.l < h.r && h.t < boxes.toc.b && boxes.toc.t < h.b;
      assert.ok(!overlap, `header part ${JSON.stringify(h)} under the contents ${JSON.stringify(boxes.toc)}`);
    }
    // the wide tables scroll inside their own box
    const tables = await page.$$eval('.table-wrap', (ws) => ws.map((w) => getComputedStyle(w).overflowX));
    assert.ok(tables.every((o) => o === 'auto'), 'a table box does not scroll');
    assert.deepEqual(problems, []);
    if (page !== desktop.page) await context.close();
  });
}

for (const width of [390, 1440]) {
  test(`no text clipped at ${width} px, every block open`, async () => {
    const { page, problems, context } = await open(width, 900);
    await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
    // let the charts and views resize to their opened blocks
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    const clipped = await page.evaluate(() => {
      const out = [];
      const name = (el) => `${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}${el.className && typeof el.className === 'string' ? '.' + el.className.split(' ')[0] : ''}`;
      const cuts = (o) => o === 'hidden' || o === 'clip';
      const scrolls = (o) => o === 'auto' || o === 'scroll';
      // 1. Text cut by a box that hides its overflow (no scroll bar to reach it).
      const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        // (the skip link is hidden on purpose until it has the focus)
        if (!n.textContent.trim() || !n.parentElement || n.parentElement.closest('svg, script, style, noscript, .skip-link'))
          continue;
        const range = document.createRange();
        range.selectNodeContents(n);
        const r = range.getBoundingClientRect();
        if (r.width === 0 || r.height === 0) continue;
        for (let p = n.parentElement; p && p !== document.body; p = p.parentElement) {
          const cs = getComputedStyle(p);
          const b = p.getBoundingClientRect();
          if ((cuts(cs.overflowX) && (r.left < b.left - 1 || r.right > b.right + 1)) ||
              (cuts(cs.overflowY) && (r.top < b.top - 1 || r.bottom > b.bottom + 1))) {
            out.push(`"${n.textContent.trim().slice(0, 40)}" cut by ${name(p)}`);
            break;
          }
          if (scrolls(cs.overflowX) || scrolls(cs.overflowY)) break;  // reachable by scrolling
        }
      }
      // 2. Captions and notes read whole inside a scrolling box, not by scrolling it.
      for (const c of document.querySelectorAll('caption, figcaption, p.note, .chart-title')) {
        const r = c.getBoundingClientRect();
        if (r.width === 0) continue;
        for (let p = c.parentElement; p && p !== document.body; p = p.parentElement) {
          const cs = getComputedStyle(p);
          if (!scrolls(cs.overflowX)) continue;
          const b = p.getBoundingClientRect();
          if (r.left < b.left - 1 || r.right > b.left + p.clientWidth + 1)
            out.push(`${name(c)} "${c.textContent.trim().slice(0, 40)}" wider than its scroll box ${name(p)}`);
          break;
        }
      }
      // A table's box takes the width it is given (it is a size container,
      // so it must not sit where its width would come from its content).
      for (const w of document.querySelectorAll('.table-wrap')) {
        const t = w.querySelector('table');
        if (w.getBoundingClientRect().width === 0 || !t) continue;
        if (w.clientWidth < Math.min(t.getBoundingClientRect().width, 200) - 1)
          out.push(`${name(t)} in a box ${w.clientWidth} px wide`);
      }
      // 3. SVG text inside its picture.
      for (const t of document.querySelectorAll('svg text')) {
        const svg = t.ownerSVGElement;
        if (!svg || svg.getBoundingClientRect().width === 0) continue;
        const r = t.getBoundingClientRect(), b = svg.getBoundingClientRect();
        if (r.width === 0) continue;
        if (r.left < b.left - 1 || r.right > b.right + 1 || r.top < b.top - 1 || r.bottom > b.bottom + 1)
          out.push(`svg text "${t.textContent.trim().slice(0, 40)}" outside its picture`);
      }
      return out;
    });
    assert.deepEqual(clipped.slice(0, 20), [], `${clipped.length} clipped text(s)`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('prints to a multi-page PDF with the charts and no contents column over the text', async () => {
  const { page, problems } = desktop;
  await page.emulateMedia({ media: 'print' });
  const printed = await page.evaluate(() => {
    const toc = getComputedStyle(document.querySelector('nav#toc'));
    const canvases = [...document.querySelectorAll('.chart canvas')].map((c) => c.getBoundingClientRect());
    return { tocHidden: toc.display === 'none', tocPosition: toc.position, charts: canvases.length,
      visible: canvases.filter((r) => r.width > 100 && r.height > 50).length,
      bodyWidth: document.querySelector('main').getBoundingClientRect().width };
  });
  assert.ok(printed.tocHidden || !['fixed', 'sticky'].includes(printed.tocPosition), 'contents fixed over the text in print');
  assert.ok(printed.charts > 0 && printed.visible === printed.charts, `${printed.visible} of ${printed.charts} charts visible in print`);
  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  const text = pdf.toString('latin1');
  assert.ok(text.startsWith('%PDF-'), 'not a PDF');
  const pages = (text.match(/\/Type\s*\/Page[^s]/g) || []).length;
  assert.ok(pages >= 2, `the PDF has ${pages} page(s)`);
  const images = (text.match(/\/Subtype\s*\/Image/g) || []).length;
  assert.ok(images >= Math.min(printed.charts, 3), `the PDF holds ${images} images for ${printed.charts} charts`);
  if (process.env.PDF) writeFileSync(process.env.PDF, pdf);
  await page.emulateMedia({ media: 'screen' });
  assert.deepEqual(problems, []);
});
