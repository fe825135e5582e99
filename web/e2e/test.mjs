// End-to-end test of the web build: serves target/web on 127.0.0.1, opens it in Debian's
// headless Chromium (playwright-core drives /usr/bin/chromium), and fails unless the
// workbench painted its first frame within 5 s of the page's load, the picture shows the
// navigation and a canvas, a key press changes the picture, a reload keeps it (the state in
// the local storage), every panel opens by its address (`#scanline`) and paints, and the
// console shows no error.
// Usage: node test.mjs [WEB_DIR] (default ../../target/web); CHROMIUM overrides the browser.
import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(process.argv[2] ?? path.join(here, "../../target/web"));
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const FIRST_FRAME_LIMIT_MS = 5000;

function fail(message) {
  console.error(`web-e2e: FAILED: ${message}`);
  process.exit(1);
}

if (!fs.existsSync(path.join(root, "index.html"))) {
  fail(`${root}/index.html is missing (run scripts/build-web.sh first)`);
}

const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
  ".png": "image/png",
};
const server = http.createServer((req, res) => {
  const url = new URL(req.url, "http://127.0.0.1");
  const rel = url.pathname === "/" ? "index.html" : decodeURIComponent(url.pathname.slice(1));
  const file = path.resolve(root, rel);
  if (!file.startsWith(root) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    res.writeHead(404).end("not found");
    return;
  }
  res.writeHead(200, { "content-type": types[path.extname(file)] ?? "application/octet-stream" });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const base = `http://127.0.0.1:${server.address().port}/`;

// A PNG as { width, height, rgba }: 8-bit RGB or RGBA, not interlaced (Chromium's screenshots).
function decodePng(buf) {
  let pos = 8;
  let width = 0, height = 0, colorType = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString("ascii", pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) fail("unexpected PNG format");
      colorType = data[9];
    } else if (type === "IDAT") {
      idat.push(data);
    }
    pos += 12 + len;
  }
  const channels = colorType === 6 ? 4 : colorType === 2 ? 3 : fail(`PNG colour type ${colorType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rgba = Buffer.alloc(width * height * 4);
  const prev = Buffer.alloc(stride);
  const line = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let v = src[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = v & 255;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 3; k++) rgba[(y * width + x) * 4 + k] = line[x * channels + k];
      rgba[(y * width + x) * 4 + 3] = channels === 4 ? line[x * channels + 3] : 255;
    }
    line.copy(prev);
  }
  return { width, height, rgba };
}

// In the rectangle [x0, x1) × [y0, y1): the share of pixels far from the region's most common
// colour (ink), and how many distinct colours there are.
function region(img, x0, y0, x1, y1) {
  const counts = new Map();
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const key = (img.rgba[i] << 16) | (img.rgba[i + 1] << 8) | img.rgba[i + 2];
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
  }
  const [bg] = [...counts.entries()].sort((p, q) => q[1] - p[1])[0];
  let ink = 0;
  for (const [key, n] of counts) {
    const d = Math.abs((key >> 16) - (bg >> 16)) + Math.abs(((key >> 8) & 255) - ((bg >> 8) & 255)) +
      Math.abs((key & 255) - (bg & 255));
    if (d > 96) ink += n;
  }
  return { ink: ink / ((x1 - x0) * (y1 - y0)), colours: counts.size };
}

const browser = await chromium.launch({
  executablePath: browserPath,
  args: [
    "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync",
    // WebGL2 on the CPU: SwiftShader through ANGLE (a machine without a GPU).
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
  ],
});
const errors = [];
let firstFrameMs = null;
let wallToFirstFrameMs = null;
let started = 0;
let resolveFirst;
const firstFrame = new Promise((resolve) => { resolveFirst = resolve; });
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 940 } });
  page.on("console", (msg) => {
    const text = msg.text();
    if (msg.type() === "error") errors.push(`console: ${text}`);
    const m = /cg-workbench: first frame after (\d+) ms/.exec(text);
    if (m) {
      firstFrameMs = Number(m[1]);
      wallToFirstFrameMs = Date.now() - started;
      resolveFirst();
    }
  });
  page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  started = Date.now();
  await page.goto(base);
  await Promise.race([firstFrame, new Promise((r) => setTimeout(r, 30000))]);
  if (firstFrameMs === null) {
    fail(`no first frame within 30 s (${errors.join("; ") || "no error in the console"})`);
  }
  await page.waitForTimeout(1000);
  const shot = decodePng(await page.screenshot());
  // The navigation (left, 200 px wide) holds text; the panel beside it a canvas with a grid.
  const nav = region(shot, 0, 40, 200, 600);
  const panel = region(shot, 210, 120, 1000, 800);
  const firstLoadMs = firstFrameMs;
  await page.keyboard.press("End");
  await page.waitForTimeout(1000);
  const after = decodePng(await page.screenshot());
  let changed = 0;
  for (let i = 0; i < shot.rgba.length; i += 4) {
    if (shot.rgba[i] !== after.rgba[i] || shot.rgba[i + 1] !== after.rgba[i + 1] ||
        shot.rgba[i + 2] !== after.rgba[i + 2]) changed++;
  }
  // Nothing entered is lost: the step reached is saved when the page goes (pagehide) and
  // shown again after a reload.
  firstFrameMs = null;
  const again = new Promise((resolve) => { resolveFirst = resolve; });
  await page.reload();
  await Promise.race([again, new Promise((r) => setTimeout(r, 30000))]);
  if (firstFrameMs === null) fail("no first frame after the reload");
  await page.waitForTimeout(1000);
  const saved = await page.evaluate(() => localStorage.getItem("cg-workbench-state"));
  if (!saved || !saved.includes("bresenham")) fail(`no saved state in the local storage: ${saved}`);
  const reloaded = decodePng(await page.screenshot());
  let kept = 0;
  for (let i = 0; i < after.rgba.length; i += 4) {
    if (after.rgba[i] === reloaded.rgba[i] && after.rgba[i + 1] === reloaded.rgba[i + 1] &&
        after.rgba[i + 2] === reloaded.rgba[i + 2]) kept++;
  }
  const keptShare = kept / (after.rgba.length / 4);
  const report = {
    first_frame_ms: firstLoadMs,
    first_frame_after_reload_ms: firstFrameMs,
    picture_kept_after_reload: Number(keptShare.toFixed(4)),
    wall_to_first_frame_ms: wallToFirstFrameMs,
    nav_ink: Number(nav.ink.toFixed(4)),
    panel_colours: panel.colours,
    pixels_changed_by_end_key: changed,
    bundle_bytes: fs.readdirSync(root).reduce((n, f) => n + fs.statSync(path.join(root, f)).size, 0),
  };
  console.log(`web-e2e: ${JSON.stringify(report)}`);
  if (process.env.WEB_E2E_SHOT) fs.writeFileSync(process.env.WEB_E2E_SHOT, await page.screenshot());
  if (errors.length) fail(errors.join("; "));
  if (firstLoadMs > FIRST_FRAME_LIMIT_MS) fail(`first frame after ${firstLoadMs} ms (limit ${FIRST_FRAME_LIMIT_MS})`);
  if (keptShare < 0.99) fail(`after a reload only ${keptShare} of the picture is as it was (the step was not kept)`);
  if (nav.ink < 0.01) fail(`the navigation looks empty (ink ${nav.ink})`);
  if (panel.colours < 40) fail(`the panel looks blank (${panel.colours} colours)`);
  if (changed < 200) fail(`the End key changed only ${changed} pixels`);
  // Every panel runs in the browser: `#name` in the address opens it (a reload each, through
  // a changed query); each paints its canvas and differs from the Bresenham panel's picture.
  const panels = ["vectors", "colour", "optics", "phong", "transform", "pipeline", "storage",
    "textures", "clip_line", "clip_polygon", "clip_homogeneous", "wtv", "bresenham", "scanline",
    "raytrace", "blending"];
  const tour = {};
  for (const [i, name] of panels.entries()) {
    firstFrameMs = null;
    const shown = new Promise((resolve) => { resolveFirst = resolve; });
    await page.goto(`${base}?panel=${i}#${name}`);
    await Promise.race([shown, new Promise((r) => setTimeout(r, 30000))]);
    if (firstFrameMs === null) fail(`panel ${name}: no first frame`);
    await page.waitForTimeout(1500);
    const img = decodePng(await page.screenshot());
    const painted = region(img, 210, 120, 1000, 800);
    let differs = 0;
    for (let k = 0; k < img.rgba.length; k += 4) {
      if (img.rgba[k] !== shot.rgba[k] || img.rgba[k + 1] !== shot.rgba[k + 1]) differs++;
    }
    tour[name] = { first_frame_ms: firstFrameMs, colours: painted.colours, differs };
    if (painted.colours < 40) fail(`panel ${name} looks blank (${painted.colours} colours)`);
    if (name !== "bresenham" && differs < 5000) fail(`panel ${name} was not opened (${differs} pixels differ)`);
    if (process.env.WEB_E2E_SHOT) fs.writeFileSync(`${process.env.WEB_E2E_SHOT}.${name}.png`, await page.screenshot());
  }
  console.log(`web-e2e: panels ${JSON.stringify(tour)}`);
  if (errors.length) fail(errors.join("; "));

  if (process.env.WEB_E2E_BENCH) {
    // The renderer's bench scene in the browser (one thread), for comparing with the
    // desktop's `cg-workbench bench --threads 1 --frames 20`.
    const benchPage = await browser.newPage({ viewport: { width: 1500, height: 940 } });
    const line = new Promise((resolve) => {
      benchPage.on("console", (msg) => {
        const m = /cg-workbench: bench (\{.*\})/.exec(msg.text());
        if (m) resolve(m[1]);
      });
    });
    await benchPage.goto(`${base}?bench`);
    const result = await Promise.race([line, new Promise((r) => setTimeout(() => r(null), 180000))]);
    if (result === null) fail("the bench logged no result within 180 s");
    console.log(`web-e2e: bench ${result}`);
  }
  console.log("web-e2e: ok");
} finally {
  await browser.close();
  server.close();
}
