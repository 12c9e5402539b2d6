// The report in a real browser: Debian's chromium, headless, driven by playwright-core (which
// never downloads a browser here). Opens REPORT_HTML from disk with the network refused, and
// fails on a console error or page error, a plot canvas left blank, or a map without its land
// and ground-track paths; saves a screenshot of the whole page.
//   node browser_test.cjs PLAYWRIGHT_CORE_DIR REPORT_HTML SCREENSHOT_PNG PROFILE_DIR
"use strict";
const [playwrightDir, reportHtml, screenshot, profileDir] = process.argv.slice(2);
const { chromium } = require(playwrightDir);
const path = require("path");

const k_min_drawn_pixels = 500;  // axes, grid and one curve of a 600 x 260 plot are far more

async function main() {
  const context = await chromium.launchPersistentContext(profileDir, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--no-first-run", "--disable-sync", "--disable-quic"],
    viewport: { width: 1300, height: 900 },
  });
  const errors = [];
  const page = context.pages()[0] || await context.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push("console: " + m.text()); });
  page.on("pageerror", (e) => errors.push("page error: " + e.message));
  // Anything but the file itself is a request the page must not make.
  await page.route("**/*", (route) => {
    const url = route.request().url();
    if (url.startsWith("file:")) return route.continue();
    errors.push("network request: " + url);
    return route.abort();
  });
  await page.goto("file://" + path.resolve(reportHtml), { waitUntil: "load" });
  const canvases = await page.evaluate(() => Array.from(document.querySelectorAll("canvas")).map((c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] !== 0) ++drawn;
    return drawn;
  }));
  const maps = await page.evaluate(() => ({
    land: document.querySelectorAll("svg.map path.land").length,
    track: document.querySelectorAll("svg.map path.track").length,
    landLength: Math.max(0, ...Array.from(document.querySelectorAll("svg.map path.land")).map((p) => p.getAttribute("d").length)),
  }));
  await page.screenshot({ path: screenshot, fullPage: true });
  await context.close();

  if (canvases.length < 8) errors.push(`${canvases.length} plot canvases, expected at least 8`);
  canvases.forEach((n, i) => { if (n < k_min_drawn_pixels) errors.push(`canvas ${i} is blank (${n} pixels drawn)`); });
  if (maps.land < 1 || maps.landLength < 1000) errors.push("no land drawn on the map");
  if (maps.track < 1) errors.push("no ground track on the map");
  if (errors.length) {
    console.error(errors.join("\n"));
    process.exit(1);
  }
  console.log(`report ok: ${canvases.length} plots drawn, ${maps.land} maps; screenshot ${screenshot}`);
}

main().catch((e) => { console.error(e); process.exit(1); });
