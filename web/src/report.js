/* suspsim report: draws report.html from the JSON embedded in it.
 *
 * Every text of the data (scenario names, descriptions, keys, table cells) reaches the page
 * through textContent or an SVG text node, never through innerHTML, so that text from a
 * scenario file shows as text and cannot run as script. The time series are drawn with uPlot
 * (embedded before this file); the box plots are plain SVG.
 */
(function () {
  "use strict";

  const SVG_NS = "http://www.w3.org/2000/svg";
  const state = { plots: [], distributions: [], tables: [], ready: false };
  window.suspsimReport = state;

  function el(tag, attrs, text) {
    const node = document.createElement(tag);
    if (attrs) for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
    if (text !== undefined && text !== null) node.textContent = String(text);
    return node;
  }

  function svg(tag, attrs, text) {
    const node = document.createElementNS(SVG_NS, tag);
    if (attrs) for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
    if (text !== undefined && text !== null) node.textContent = String(text);
    return node;
  }

  // Numbers as a reader wants them: 4 significant digits, exponent for very small or large.
  function formatNumber(v) {
    if (v === null || v === undefined || Number.isNaN(v)) return "–";
    if (!Number.isFinite(v)) return v > 0 ? "inf" : "-inf";
    if (Number.isInteger(v) && Math.abs(v) < 1e9) return String(v);
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(3);
    return String(Number(v.toPrecision(4)));
  }

  /* ---- tables: sortable by any column (numbers numerically, text alphabetically) -------- */

  function verdictClass(text) {
    const t = String(text).toLowerCase();
    if (t.startsWith("does not hold") || t.startsWith("fails")) return "verdict-fails";
    if (t.startsWith("holds")) return "verdict-holds";
    return "";
  }

  function renderTable(section, host) {
    const wrap = el("div", { class: "table-wrap" });
    const table = el("table", { class: "report-table", id: "table-" + section.id });
    const thead = el("thead");
    const headRow = el("tr");
    section.columns.forEach((name) => headRow.appendChild(el("th", { scope: "col" }, name)));
    thead.appendChild(headRow);
    const tbody = el("tbody");
    const rows = section.rows.map((cells) => {
      const tr = el("tr");
      cells.forEach((cell, c) => {
        const numeric = typeof cell === "number" || cell === null;
        const td = el("td", { class: numeric ? "num" : "text" });
        td.textContent = numeric ? formatNumber(cell) : String(cell);
        if (numeric && cell !== null) td.title = String(cell);
        if (c === section.verdict_column) {
          const v = verdictClass(cell);
          if (v) td.classList.add(v);
        }
        tr.appendChild(td);
      });
      return { tr, cells };
    });
    rows.forEach((r) => tbody.appendChild(r.tr));
    table.appendChild(thead);
    table.appendChild(tbody);
    wrap.appendChild(table);
    host.appendChild(wrap);

    let sorted = { column: -1, ascending: true };
    Array.from(headRow.children).forEach((th, c) => {
      th.addEventListener("click", () => {
        const ascending = sorted.column === c ? !sorted.ascending : true;
        sorted = { column: c, ascending };
        const key = (r) => r.cells[c];
        rows.sort((a, b) => compareCells(key(a), key(b)) * (ascending ? 1 : -1));
        rows.forEach((r) => tbody.appendChild(r.tr));
        Array.from(headRow.children).forEach((h) => h.removeAttribute("aria-sort"));
        th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
      });
    });
    state.tables.push({ id: section.id, element: table, rows: section.rows.length });
  }

  function compareCells(a, b) {
    const an = typeof a === "number", bn = typeof b === "number";
    if (an && bn) return a - b;
    if (a === null || a === undefined) return 1;
    if (b === null || b === undefined) return -1;
    if (an !== bn) return an ? -1 : 1;
    return String(a).localeCompare(String(b), undefined, { numeric: true });
  }

  /* ---- time series: uPlot with wheel zoom, shift-drag pan, shaded fault windows ---------- */

  function shadeBands(bands) {
    return (u) => {
      if (!bands || bands.length === 0) return;
      const ctx = u.ctx;
      ctx.save();
      ctx.fillStyle = "rgba(120, 120, 120, 0.13)";
      const top = u.bbox.top, height = u.bbox.height;
      for (const [a, b] of bands) {
        const x0 = Math.max(u.bbox.left, u.valToPos(a, "x", true));
        const x1 = Math.min(u.bbox.left + u.bbox.width, u.valToPos(b, "x", true));
        if (x1 > x0) ctx.fillRect(x0, top, x1 - x0, height);
      }
      ctx.restore();
    };
  }

  // Wheel zooms the time axis around the cursor; shift+wheel pans it.
  function attachWheel(u, full) {
    u.over.addEventListener(
      "wheel",
      (e) => {
        e.preventDefault();
        const x = u.scales.x;
        const range = x.max - x.min;
        let min, max;
        if (e.shiftKey) {
          const d = range * 0.15 * Math.sign(e.deltaY || e.deltaX);
          min = x.min + d;
          max = x.max + d;
        } else {
          const rect = u.over.getBoundingClientRect();
          const at = u.posToVal(e.clientX - rect.left, "x");
          const f = e.deltaY < 0 ? 0.8 : 1.25;
          min = at - (at - x.min) * f;
          max = at + (x.max - at) * f;
        }
        if (max - min >= full.max - full.min) {
          min = full.min;
          max = full.max;
        }
        if (min < full.min) { max += full.min - min; min = full.min; }
        if (max > full.max) { min -= max - full.max; max = full.max; }
        u.setScale("x", { min, max });
      },
      { passive: false }
    );
  }

  // Shift+drag (or the middle button) pans; a plain drag zooms (uPlot's own selection).
  function panningMouseDown(full) {
    return (u, target, handler) => (e) => {
      if (!(e.shiftKey || e.button === 1)) return handler(e);
      e.preventDefault();
      const x0 = e.clientX, min0 = u.scales.x.min, max0 = u.scales.x.max;
      const perPx = (max0 - min0) / u.bbox.width * (window.devicePixelRatio || 1);
      const move = (m) => {
        let d = -(m.clientX - x0) * perPx;
        if (min0 + d < full.min) d = full.min - min0;
        if (max0 + d > full.max) d = full.max - max0;
        u.setScale("x", { min: min0 + d, max: max0 + d });
      };
      const up = () => {
        document.removeEventListener("mousemove", move);
        document.removeEventListener("mouseup", up);
      };
      document.addEventListener("mousemove", move);
      document.addEventListener("mouseup", up);
      return null;
    };
  }

  function seriesOptions(s) {
    const common = {
      label: s.label,
      stroke: s.colour,
      width: s.width || 1.5,
      spanGaps: false,
      value: (u, v) => formatNumber(v),
    };
    if (s.dash && s.dash.length) common.dash = s.dash;
    if (s.kind === "points") {
      return Object.assign(common, {
        paths: () => null,
        points: { show: true, size: 7, width: 1.5, stroke: s.colour, fill: "#ffffff" },
      });
    }
    return Object.assign(common, { points: { show: false } });
  }

  function renderFigures(section, host, grids) {
    const grid = el("div", { class: "figure-grid" });
    host.appendChild(grid);
    const group = [];
    let syncing = false;
    for (const fig of section.figures) {
      const box = el("div", { class: "figure", id: "figure-" + fig.id });
      const h = el("h3", null, fig.title);
      const reset = el("button", { type: "button", title: "Show the whole run" }, "reset zoom");
      h.appendChild(reset);
      box.appendChild(h);
      const plotHost = el("div", { class: "plot" });
      box.appendChild(plotHost);
      grid.appendChild(box);

      const x = grids[fig.grid];
      const full = { min: x[0], max: x[x.length - 1] };
      const width = Math.max(320, plotHost.clientWidth || 560);
      const opts = {
        width,
        height: 300,
        cursor: {
          sync: { key: "suspsim-" + section.id },
          bind: { mousedown: panningMouseDown(full) },
          drag: { x: true, y: false },
        },
        scales: { x: { time: false } },
        legend: { live: true },
        series: [{ label: "t (s)", value: (u, v) => (v == null ? "–" : v.toFixed(4)) }].concat(
          fig.series.map(seriesOptions)
        ),
        axes: [
          { label: "t (s)" },
          { label: fig.y_label, size: 72, values: (u, ticks) => ticks.map(formatNumber) },
        ],
        hooks: {
          drawClear: [shadeBands(fig.shaded)],
          setScale: [
            (u, key) => {
              if (key !== "x" || syncing) return;
              syncing = true;
              for (const other of group) {
                if (other !== u) other.setScale("x", { min: u.scales.x.min, max: u.scales.x.max });
              }
              syncing = false;
            },
          ],
        },
      };
      const data = [x].concat(fig.series.map((s) => s.y));
      const u = new uPlot(opts, data, plotHost);
      attachWheel(u, full);
      reset.addEventListener("click", () => u.setScale("x", full));
      group.push(u);
      state.plots.push({
        id: fig.id,
        title: fig.title,
        section: section.id,
        series: fig.series.map((s) => s.label),
        colours: fig.series.map((s) => s.colour),
        uplot: u,
        element: box,
      });
      if (fig.note) box.appendChild(el("p", { class: "note" }, fig.note));
    }
    const resize = () => {
      for (const u of group) {
        const w = u.root.parentElement.clientWidth;
        if (w > 0 && Math.abs(w - u.width) > 4) u.setSize({ width: w, height: 300 });
      }
    };
    window.addEventListener("resize", resize);
    requestAnimationFrame(resize);
  }

  /* ---- distributions: one box plot per group (quartiles, 1.5 IQR whiskers, outliers) ------- */

  function quantile(sorted, q) {
    if (sorted.length === 0) return NaN;
    const pos = (sorted.length - 1) * q;
    const lo = Math.floor(pos), hi = Math.ceil(pos);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
  }

  function boxStats(values) {
    const v = values.filter((x) => x !== null && Number.isFinite(x)).sort((a, b) => a - b);
    const q1 = quantile(v, 0.25), median = quantile(v, 0.5), q3 = quantile(v, 0.75);
    const iqr = q3 - q1;
    const inside = v.filter((x) => x >= q1 - 1.5 * iqr && x <= q3 + 1.5 * iqr);
    return {
      n: v.length, q1, median, q3,
      low: inside.length ? inside[0] : NaN,
      high: inside.length ? inside[inside.length - 1] : NaN,
      outliers: v.filter((x) => x < q1 - 1.5 * iqr || x > q3 + 1.5 * iqr),
      min: v[0], max: v[v.length - 1],
    };
  }

  function niceTicks(lo, hi, count) {
    if (!(hi > lo)) return [lo];
    const step0 = (hi - lo) / count;
    const mag = Math.pow(10, Math.floor(Math.log10(step0)));
    const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= step0) || step0;
    const ticks = [];
    for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push(t);
    return ticks;
  }

  function drawBoxPlot(chart, host, logScale) {
    host.textContent = "";
    const stats = chart.groups.map((g) => ({ label: g.label, s: boxStats(g.values) }));
    const W = 900, H = 360, left = 80, right = 16, top = 14, bottom = 110;
    const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, role: "img" });
    root.appendChild(svg("title", null, chart.title));
    const all = stats.flatMap((g) => [g.s.min, g.s.max]).filter((x) => Number.isFinite(x));
    const tf = logScale ? (v) => Math.log10(v) : (v) => v;
    let lo = Math.min(...all.map(tf)), hi = Math.max(...all.map(tf));
    if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
    const pad = (hi - lo) * 0.05;
    lo -= pad; hi += pad;
    const y = (v) => top + (H - top - bottom) * (1 - (tf(v) - lo) / (hi - lo));
    const axis = svg("g", { class: "axis" });
    axis.appendChild(svg("line", { x1: left, y1: top, x2: left, y2: H - bottom }));
    for (const t of niceTicks(lo, hi, 6)) {
      const yy = top + (H - top - bottom) * (1 - (t - lo) / (hi - lo));
      axis.appendChild(svg("line", { x1: left - 4, y1: yy, x2: left, y2: yy }));
      const label = logScale ? formatNumber(Math.pow(10, t)) : formatNumber(t);
      axis.appendChild(svg("text", { x: left - 7, y: yy + 4, "text-anchor": "end" }, label));
    }
    const yl = svg("text", { x: 14, y: (H - bottom + top) / 2, "text-anchor": "middle",
      transform: `rotate(-90 14 ${(H - bottom + top) / 2})` }, chart.y_label);
    axis.appendChild(yl);
    root.appendChild(axis);
    const slot = (W - left - right) / Math.max(1, stats.length);
    stats.forEach((g, i) => {
      const cx = left + slot * (i + 0.5), bw = Math.min(46, slot * 0.6);
      const grp = svg("g");
      const s = g.s;
      grp.appendChild(svg("title", null,
        `${g.label}: n ${s.n}, median ${formatNumber(s.median)}, quartiles ${formatNumber(s.q1)}` +
        ` to ${formatNumber(s.q3)}, min ${formatNumber(s.min)}, max ${formatNumber(s.max)}`));
      if (s.n > 0 && (!logScale || s.min > 0)) {
        grp.appendChild(svg("line", { class: "whisker", x1: cx, x2: cx, y1: y(s.low), y2: y(s.q1) }));
        grp.appendChild(svg("line", { class: "whisker", x1: cx, x2: cx, y1: y(s.q3), y2: y(s.high) }));
        grp.appendChild(svg("rect", { class: "box", x: cx - bw / 2, width: bw,
          y: y(s.q3), height: Math.max(1, y(s.q1) - y(s.q3)) }));
        grp.appendChild(svg("line", { class: "median", x1: cx - bw / 2, x2: cx + bw / 2,
          y1: y(s.median), y2: y(s.median) }));
        for (const o of s.outliers) grp.appendChild(svg("circle", { class: "outlier", cx, cy: y(o), r: 3 }));
      }
      const ly = H - bottom + 12;
      grp.appendChild(svg("text", { x: cx, y: ly, "text-anchor": "end",
        transform: `rotate(-40 ${cx} ${ly})` }, g.label));
      root.appendChild(grp);
    });
    host.appendChild(root);
  }

  function renderDistributions(section, host) {
    const grid = el("div", { class: "figure-grid" });
    host.appendChild(grid);
    for (const chart of section.charts) {
      const box = el("div", { class: "dist", id: "dist-" + chart.id });
      const h = el("h3", null, chart.title);
      box.appendChild(h);
      const plot = el("div");
      const positive = chart.groups.every((g) => g.values.every((v) => v === null || v > 0));
      let log = false;
      if (positive) {
        const toggle = el("button", { type: "button" }, "log scale");
        toggle.addEventListener("click", () => {
          log = !log;
          toggle.textContent = log ? "linear scale" : "log scale";
          drawBoxPlot(chart, plot, log);
        });
        h.appendChild(toggle);
      }
      box.appendChild(plot);
      grid.appendChild(box);
      drawBoxPlot(chart, plot, false);
      state.distributions.push({ id: chart.id, groups: chart.groups.length, element: box });
    }
  }

  /* ---- the page --------------------------------------------------------------------------- */

  function render(data) {
    document.title = data.title;
    const head = el("header", { class: "report-head" });
    head.appendChild(el("h1", null, data.title));
    if (data.subtitle) head.appendChild(el("p", null, data.subtitle));
    if (data.generator) head.appendChild(el("p", null, data.generator));
    document.body.appendChild(head);
    const nav = el("nav", { class: "report-nav" });
    document.body.appendChild(nav);
    const main = el("main");
    document.body.appendChild(main);
    for (const section of data.sections) {
      const s = el("section", { class: "report-section", id: "section-" + section.id });
      s.appendChild(el("h2", null, section.title));
      if (section.note) s.appendChild(el("p", { class: "note" }, section.note));
      main.appendChild(s);
      nav.appendChild(el("a", { href: "#section-" + section.id }, section.title));
      if (section.kind === "table") renderTable(section, s);
      else if (section.kind === "figures") renderFigures(section, s, data.grids);
      else if (section.kind === "distributions") renderDistributions(section, s);
      else if (section.kind === "text") s.appendChild(el(section.pre ? "pre" : "p",
        { class: section.pre ? "scenario" : "" }, section.text));
    }
  }

  function start() {
    const source = document.getElementById("suspsim-data");
    render(JSON.parse(source.textContent));
    state.ready = true;
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
