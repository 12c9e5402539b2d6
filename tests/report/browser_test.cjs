// The report in a real browser: Debian's chromium, headless, driven by playwright-core (which
// never downloads a browser here). Opens REPORT_HTML from disk with the network refused, and
// fails on a console error or page error, a plot canvas left blank, or a map without its land
// and, for a run (KIND run), its ground track, for a campaign (KIND montecarlo) its impact
// ellipses and impacts, or fewer canvases than the campaign has histograms and scatter plots;
// saves a screenshot of the whole page.
//   node browser_test.cjs PLAYWRIGHT_CORE_DIR REPORT_HTML SCREENSHOT_PNG PROFILE_DIR [KIND]
"use strict";
const [playwrightDir, reportHtml, screenshot, profileDir, kind = "run"] = process.argv.slice(2);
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
  const maps = await page.evaluate(() => {
    const count = (selector) => document.querySelectorAll(selector).length;
    const mc = JSON.parse(document.getElementById("simspace-data").textContent).montecarlo;
    const histograms = mc ? Object.values(mc.histograms || {}).filter((h) => h.counts.length).length : 0;
    return {
      land: count("svg.map path.land"),
      track: count("svg.map path.track"),
      ellipse: count("svg.map path.ellipse"),
      scatter: count("svg.map path.scatter"),
      landLength: Math.max(0, ...Array.from(document.querySelectorAll("svg.map path.land")).map((p) => p.getAttribute("d").length)),
      expectedCanvases: mc ? histograms + (mc.statistics.ellipses || []).length : 8,
      impactEllipses: mc ? (mc.impact_ellipses ? mc.impact_ellipses.features.length : 0) : 0,
    };
  });
  await page.screenshot({ path: screenshot, fullPage: true });
  await context.close();

  if (canvases.length < maps.expectedCanvases) errors.push(`${canvases.length} plot canvases, expected at least ${maps.expectedCanvases}`);
  canvases.forEach((n, i) => { if (n < k_min_drawn_pixels) errors.push(`canvas ${i} is blank (${n} pixels drawn)`); });
  if (maps.land < 1 || maps.landLength < 1000) errors.push("no land drawn on the map");
  if (kind === "run" && maps.track < 1) errors.push("no ground track on the map");
  if (kind === "montecarlo") {
    if (maps.impactEllipses < 1) errors.push("the campaign's report holds no impact ellipse");
    // Each ellipse on the world map and again on the regional one.
    if (maps.ellipse < 2 * maps.impactEllipses) errors.push(`${maps.ellipse} impact ellipse paths, expected ${2 * maps.impactEllipses}`);
    if (maps.scatter < 1) errors.push("no samples' impacts on the map");
  }
  if (errors.length) {
    console.error(errors.join("\n"));
    process.exit(1);
  }
  console.log(`report ok: ${canvases.length} plots drawn, ${maps.land} maps, ${maps.ellipse} impact ellipse paths; screenshot ${screenshot}`);
}

main().catch((e) => { console.error(e); process.exit(1); });
