// Opens suspsim's report.html files in headless Chromium (Debian's /usr/bin/chromium, driven
// over the DevTools protocol by playwright-core from web/node_modules) and checks what a reader
// would see:
//   - no console error and no uncaught exception while the page draws itself;
//   - every figure of the embedded data is a plot with its number of series (+1: time);
//   - a screenshot of each plot has non-background pixels inside its plot area;
//   - clicking a controller in a legend hides its line (its colour leaves the screenshot);
//   - a table sorts when its header is clicked;
//   - text from a scenario file that looks like markup is shown as text and runs nothing.
//
//   - the reports of a study and of a league draw every box plot and table, without errors.
//
// Usage: node report_test.mjs --web DIR --suspsim EXE --source DIR --work DIR
//   web: web/ (with node_modules); suspsim: the CLI; source: the source tree (studies/,
//   scenarios/); work: a scratch folder.
import { createRequire } from "node:module";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

function argument(name) {
  const i = process.argv.indexOf(name);
  if (i < 0 || i + 1 >= process.argv.length) {
    console.error(`report_test: missing ${name}`);
    process.exit(2);
  }
  return process.argv[i + 1];
}

const web = path.resolve(argument("--web"));
const suspsim = path.resolve(argument("--suspsim"));
const work = path.resolve(argument("--work"));
const source = path.resolve(argument("--source"));
const browserPath = process.env.SUSPSIM_CHROMIUM || "/usr/bin/chromium";
const require = createRequire(path.join(web, "package.json"));
const { chromium } = require("playwright-core");

let failures = 0;
function check(condition, what) {
  if (condition) {
    console.log(`ok   ${what}`);
  } else {
    failures += 1;
    console.log(`FAIL ${what}`);
  }
}

function run(args) {
  execFileSync(suspsim, args, { stdio: ["ignore", "inherit", "inherit"] });
}

// The report's data, read from the file as the page reads it.
function embeddedData(file) {
  const html = fs.readFileSync(file, "utf8");
  const m = html.match(/<script type="application\/json" id="suspsim-data">([\s\S]*?)<\/script>/);
  if (!m) throw new Error(`${file}: no data block`);
  return JSON.parse(m[1]);
}

function figuresOf(data) {
  return data.sections.filter((s) => s.kind === "figures").flatMap((s) => s.figures);
}

async function openReport(browser, file) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const problems = [];
  const dialogs = [];
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`exception: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
  page.on("request", (r) => {
    if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) {
      problems.push(`the report fetched ${r.url()}`);
    }
  });
  page.on("dialog", async (d) => {
    dialogs.push(d.message());
    await d.dismiss();
  });
  await page.goto(pathToFileURL(file).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.suspsimReport && window.suspsimReport.ready, null, {
    timeout: 20000,
  });
  return { page, problems, dialogs };
}

// Pixels of a screenshot (PNG, decoded by the browser itself) inside the plot area of figure
// `index`: how many differ from the background, and how many are close to `colour`.
async function plotPixels(page, index, colour) {
  const box = await page.evaluate((i) => {
    const p = window.suspsimReport.plots[i];
    p.element.scrollIntoView({ block: "center" });
    const r = p.uplot.over.getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width, height: r.height };
  }, index);
  const png = await page.screenshot({ clip: box });
  return page.evaluate(
    async ({ b64, colour }) => {
      const img = new Image();
      img.src = "data:image/png;base64," + b64;
      await img.decode();
      const c = document.createElement("canvas");
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext("2d");
      ctx.drawImage(img, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      const target = colour
        ? [1, 3, 5].map((k) => parseInt(colour.slice(k, k + 2), 16))
        : null;
      let drawn = 0, matching = 0;
      for (let k = 0; k < d.length; k += 4) {
        const [r, g, bl] = [d[k], d[k + 1], d[k + 2]];
        if (r < 245 || g < 245 || bl < 245) drawn += 1;
        if (target && Math.abs(r - target[0]) + Math.abs(g - target[1]) + Math.abs(bl - target[2]) < 40)
          matching += 1;
      }
      return { drawn, matching, total: d.length / 4 };
    },
    { b64: png.toString("base64"), colour }
  );
}

async function checkPaperReport(browser, file) {
  const data = embeddedData(file);
  const figures = figuresOf(data);
  check(figures.length >= 22, `paper: ${figures.length} figures in the data (figures 3-10 twice, 11)`);
  const { page, problems, dialogs } = await openReport(browser, file);
  check(problems.length === 0, `paper: no console error or exception (${problems.join("; ")})`);
  check(dialogs.length === 0, "paper: no dialog");

  const plots = await page.evaluate(() =>
    window.suspsimReport.plots.map((p) => ({
      id: p.id,
      series: p.uplot.series.length,
      canvas: p.element.querySelector("canvas") !== null,
    }))
  );
  check(plots.length === figures.length, `paper: ${plots.length} plots drawn for ${figures.length} figures`);
  for (let i = 0; i < figures.length; ++i) {
    const p = plots[i];
    check(
      p && p.id === figures[i].id && p.series === figures[i].series.length + 1 && p.canvas,
      `paper: plot ${figures[i].id} has ${figures[i].series.length} series and a canvas`
    );
  }
  for (let i = 0; i < plots.length; ++i) {
    const px = await plotPixels(page, i, null);
    check(px.drawn > 0.002 * px.total, `paper: screenshot of ${plots[i].id}: ${px.drawn} of ${px.total} pixels drawn`);
  }

  // Toggling afppf in the legend of figure 5 (no envelope markers in its colour's way).
  const target = figures.findIndex((f) => f.id === "fig05-fault-off");
  check(target >= 0, "paper: figure 5 (a) is there");
  const series = figures[target].series.findIndex((s) => s.label === "afppf");
  check(series >= 0, "paper: figure 5 (a) has afppf");
  const colour = figures[target].series[series].colour;
  const before = await plotPixels(page, target, colour);
  const legend = page.locator(`#figure-fig05-fault-off .u-legend .u-series`).nth(series + 1);
  await legend.locator(".u-label").click();
  const shown = await page.evaluate(
    ({ t, s }) => window.suspsimReport.plots[t].uplot.series[s + 1].show,
    { t: target, s: series }
  );
  const after = await plotPixels(page, target, colour);
  check(shown === false, "paper: a click on afppf in the legend hides its series");
  check(
    before.matching > 50 && after.matching < 0.1 * before.matching,
    `paper: afppf's colour in the plot: ${before.matching} pixels before, ${after.matching} after`
  );
  await legend.locator(".u-label").click();
  const again = await page.evaluate(
    ({ t, s }) => window.suspsimReport.plots[t].uplot.series[s + 1].show,
    { t: target, s: series }
  );
  check(again === true, "paper: a second click shows it again");

  // Zoom into the fault onset: the time axis of the whole group follows.
  const zoomed = await page.evaluate(async () => {
    const plots = window.suspsimReport.plots.filter((p) => p.section === "time-fault-on");
    plots[0].uplot.setScale("x", { min: 4.9, max: 5.3 });
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return plots.map((p) => [p.uplot.scales.x.min, p.uplot.scales.x.max]);
  });
  check(
    zoomed.length > 1 && zoomed.every(([a, b]) => Math.abs(a - 4.9) < 1e-9 && Math.abs(b - 5.3) < 1e-9),
    `paper: zooming one plot of a group zooms its ${zoomed.length} plots`
  );

  // Sorting the exits table by its third column (exit episodes), descending on a second click.
  const header = page.locator("#table-exits thead th").nth(2);
  await header.click();
  await header.click();
  const first = await page.evaluate(() =>
    Array.from(document.querySelectorAll("#table-exits tbody tr")).map((r) =>
      Number(r.children[2].title || r.children[2].textContent)
    )
  );
  const sorted = first.every((v, i) => i === 0 || first[i - 1] >= v);
  check(first.length === 12 && sorted && first[0] > 0, `paper: exits table sorted descending (${first.join(",")})`);
  await page.close();
}

async function checkEscaping(browser) {
  const name = "<script>alert(1)</script>";
  const description = "</script><img src=x onerror=alert(2)> & <!-- x";
  const scenario = path.join(work, "hostile.toml");
  const toml = execFileSync(suspsim, ["dump", "paper", "--set", `name=${name}`, "--set",
    `description=${description}`, "--set", "simulation.duration_s=1"]);
  fs.writeFileSync(scenario, toml);
  const out = path.join(work, "hostile-out");
  run(["run", scenario, "--out", out, "--html", "--quiet"]);
  const { page, problems, dialogs } = await openReport(browser, path.join(out, "report.html"));
  await page.waitForTimeout(300);
  check(dialogs.length === 0, `escaping: no alert fired (${dialogs.join("; ")})`);
  check(problems.length === 0, `escaping: no console error (${problems.join("; ")})`);
  const text = await page.evaluate(() => document.body.innerText);
  check(text.includes(name), "escaping: the scenario's name is shown as text");
  check(text.includes(description), "escaping: the description is shown as text");
  const injected = await page.evaluate(() => document.querySelectorAll("img, body script:not([type])").length);
  check(injected === 2, `escaping: no element made from the text (${injected} scripts/images, 2 expected: the page's own scripts)`);
  await page.close();
}

// Box plots: one per chart of the data, one box per group that has values.
async function checkBoxPlots(page, data, what) {
  const charts = data.sections.filter((s) => s.kind === "distributions").flatMap((s) => s.charts);
  check(charts.length > 0, `${what}: ${charts.length} box plots in the data`);
  const drawn = await page.evaluate(() =>
    window.suspsimReport.distributions.map((d) => ({
      id: d.id,
      boxes: d.element.querySelectorAll("rect.box").length,
      medians: d.element.querySelectorAll("line.median").length,
    }))
  );
  check(drawn.length === charts.length, `${what}: ${drawn.length} box plots drawn`);
  for (let i = 0; i < charts.length && i < drawn.length; ++i) {
    const groups = charts[i].groups.filter((g) => g.values.some((v) => v !== null)).length;
    check(
      drawn[i].boxes === groups && drawn[i].medians === groups,
      `${what}: box plot ${charts[i].id} has ${drawn[i].boxes} boxes for ${groups} groups`
    );
  }
}

async function checkTables(page, data, what) {
  const tables = data.sections.filter((s) => s.kind === "table");
  const rows = await page.evaluate(() => window.suspsimReport.tables.map((t) =>
    t.element.querySelectorAll("tbody tr").length));
  check(
    rows.length === tables.length && tables.every((t, i) => t.rows.length === rows[i]),
    `${what}: ${tables.length} tables with all their rows (${rows.join(",")})`
  );
}

async function checkSweepReport(browser) {
  const name = "<script>alert(3)</script> study";
  const quick = fs.readFileSync(path.join(source, "studies", "quick.toml"), "utf8");
  const study = path.join(work, "hostile-study.toml");
  fs.writeFileSync(study, quick.replace(/^name = .*$/m, `name = ${JSON.stringify(name)}`));
  const out = path.join(work, "sweep-out");
  fs.rmSync(out, { recursive: true, force: true });
  run(["sweep", study, "--out", out, "--html", "--no-figures", "--quiet"]);
  const file = path.join(out, "report.html");
  const data = embeddedData(file);
  const { page, problems, dialogs } = await openReport(browser, file);
  check(problems.length === 0, `sweep: no console error or exception (${problems.join("; ")})`);
  check(dialogs.length === 0, "sweep: the study's name ran nothing");
  check((await page.evaluate(() => document.body.innerText)).includes(name), "sweep: its name is shown as text");
  await checkBoxPlots(page, data, "sweep");
  await checkTables(page, data, "sweep");
  await page.close();
}

async function checkCompareReport(browser) {
  const out = path.join(work, "compare-out");
  run(["compare", "--scenarios", path.join(source, "scenarios"), "--controllers",
    "passive,skyhook,back-ppf", "--out", out, "--html", "--no-figures", "--quiet"]);
  const file = path.join(out, "report.html");
  const data = embeddedData(file);
  const { page, problems } = await openReport(browser, file);
  check(problems.length === 0, `compare: no console error or exception (${problems.join("; ")})`);
  await checkBoxPlots(page, data, "compare");
  await checkTables(page, data, "compare");
  await page.close();
}

const browser = await chromium.launch({
  executablePath: browserPath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  fs.mkdirSync(work, { recursive: true });
  const paperOut = path.join(work, "paper-out");
  run(["paper", "--out", paperOut, "--html", "--no-figures", "--quiet"]);
  await checkPaperReport(browser, path.join(paperOut, "report.html"));
  await checkEscaping(browser);
  await checkSweepReport(browser);
  await checkCompareReport(browser);
} finally {
  await browser.close();
}
console.log(failures === 0 ? "report_test: all checks passed" : `report_test: ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
