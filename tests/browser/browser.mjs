// Shared by the browser tests: Debian's chromium through playwright-core,
// with software WebGL (SwiftShader) and no network, and a recorder of
// everything a clean report must not do.
import { chromium } from 'playwright-core';
import { copyFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--use-gl=angle', '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
}

// report.html copied ALONE into a new empty folder: whatever it shows must
// be inside it.
export function copyAlone(reportPath) {
  const dir = mkdtempSync(join(tmpdir(), 'report-alone-'));
  const copy = join(dir, basename(reportPath));
  copyFileSync(reportPath, copy);
  return copy;
}

// Console errors, page errors, failed requests, dialogs, and any request
// that is not the page itself or inline (data:, blob:).
export function watch(page, pageUrl) {
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`failed request: ${r.url()} (${r.failure()?.errorText})`));
  page.on('dialog', (d) => { problems.push(`dialog: ${d.type()} ${d.message()}`); d.dismiss().catch(() => {}); });
  page.on('request', (r) => {
    const url = r.url();
    if (url !== pageUrl && !url.startsWith('data:') && !url.startsWith('blob:')) problems.push(`request: ${url}`);
  });
  return problems;
}

// Decodes PNG screenshots in a blank page: the first one's distinct colours
// (sampled) and pixels off the background, and how many pixels differ
// between the first and the second.
async function analyse(browser, pngs, background, palette = []) {
  const page = await browser.newPage();
  try {
    return await page.evaluate(async ([list, bg, colours]) => {
      const load = async (b64) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width; c.height = img.height;
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0);
        return { px: g.getImageData(0, 0, c.width, c.height).data, width: c.width, height: c.height };
      };
      const far = (p, i, q, j) => Math.abs(p[i] - q[j]) + Math.abs(p[i + 1] - q[j + 1]) + Math.abs(p[i + 2] - q[j + 2]) > 30;
      const images = await Promise.all(list.map(load));
      const { px, width, height } = images[0];
      const seen = new Set();
      const rgb = colours.map((h) => [1, 3, 5].map((k) => parseInt(h.substr(k, 2), 16)));
      let foreground = 0, changed = -1, matching = 0;
      const box = { left: width, right: -1, top: height, bottom: -1 };  // of the foreground
      for (let i = 0; i < px.length; i += 4) {
        if (i % (4 * 7) === 0) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
        if (far(px, i, bg, 0)) {
          ++foreground;
          const x = (i / 4) % width, y = Math.floor(i / 4 / width);
          box.left = Math.min(box.left, x); box.right = Math.max(box.right, x);
          box.top = Math.min(box.top, y); box.bottom = Math.max(box.bottom, y);
        }
        if (rgb.some((c) => Math.abs(px[i] - c[0]) + Math.abs(px[i + 1] - c[1]) + Math.abs(px[i + 2] - c[2]) <= 12)) ++matching;
      }
      if (images[1] && images[1].px.length === px.length) {
        changed = 0;
        for (let i = 0; i < px.length; i += 4) if (far(px, i, images[1].px, i)) ++changed;
      }
      return { colours: seen.size, foreground, matching, pixels: px.length / 4, width, height, changed, box };
    }, [pngs.map((p) => p.toString('base64')), background, palette]);
  } finally {
    await page.close();
  }
}

// palette: '#rrggbb' colours; `matching` counts the pixels near any of them;
// `box` bounds the pixels off the background.
export const pixelStats = (browser, png, background = [255, 255, 255], palette = []) =>
  analyse(browser, [png], background, palette);

// Pixels that differ between two same-size PNG screenshots (-1: sizes differ).
export async function pixelDifference(browser, a, b) {
  return (await analyse(browser, [a, b], [255, 255, 255])).changed;
}
