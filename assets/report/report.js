// The report's behaviour, from the JSON block #report-data: uPlot charts
// (drag to zoom, double-click to reset, hover for values; PNG and CSV
// export) and frame players; the 3-D views are in view3d.js. Charts,
// players and views of one structure share a time: moving any of them moves
// the others. No inline handlers or style attributes: the page's
// Content-Security-Policy admits only its own scripts, by hash.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("report-data").textContent);
  var palette = ["#0b5cad", "#d1495b", "#2a9d8f", "#e9a03b", "#6a4c93", "#3d5a80", "#8a5a00", "#43aa8b", "#f3722c", "#577590"];
  var CHART_HEIGHT = 260;

  // ---- time shared by the charts, players and views of one structure ----
  var buses = {};
  function bus(key) {
    if (!buses[key]) {
      buses[key] = {
        listeners: [],
        set: function (t, source) {
          this.listeners.forEach(function (l) { if (l !== source) l.apply(t); });
        }
      };
    }
    return buses[key];
  }

  // ---- charts ----
  // The i-th colour of a chart: the palette, then hues a golden angle apart
  // (so that no two series of a long chart share a colour).
  function paletteColour(i) {
    if (i < palette.length) return palette[i];
    return "hsl(" + ((i - palette.length) * 137.508 + 20) % 360 + ", 62%, " + (i % 2 ? 38 : 48) + "%)";
  }
  // Palette slots of a chart's series: one per series, or per group.
  function colourSlots(series) {
    var slots = [], groups = {}, next = 0;
    series.forEach(function (s) {
      if (s.group && groups[s.group] !== undefined) { slots.push(groups[s.group]); return; }
      if (s.group) groups[s.group] = next;
      slots.push(next++);
    });
    return slots;
  }
  function seriesOptions(s, slot, count) {
    var color = s.color || paletteColour(slot);
    var o = { label: s.label, stroke: color, width: 1.5, spanGaps: false };
    if (s.style === "dashed") o.dash = [6, 4];
    if (s.style === "step") o.paths = uPlot.paths.stepped({ align: 1 });
    o.points = { show: s.style === "points" || count <= 40, size: 5 };
    // A cloud of (x, y) samples (x sorted, e.g. displacement against force): points only.
    if (s.style === "scatter") {
      o.paths = function () { return null; };
      o.points = { show: true, size: 3, fill: color };
    }
    return o;
  }

  function chartWidth(el) { return Math.max(200, Math.floor(el.clientWidth || 460)); }

  var groups = {};  // sync key -> {plots: [], listener, applying}
  function chartGroup(key) {
    if (!groups[key]) {
      var g = { plots: [], applying: false };
      g.listener = {
        apply: function (t) {
          var p = g.plots[0];
          if (!p) return;
          g.applying = true;
          try {
            var x = p.valToPos(t, "x");
            p.setCursor({ left: x, top: p.bbox.height / (window.devicePixelRatio || 1) / 2 }, true, true);
          } finally { g.applying = false; }
        }
      };
      bus(key).listeners.push(g.listener);
      groups[key] = g;
    }
    return groups[key];
  }

  function buildChart(el, spec) {
    var group = spec.sync ? chartGroup(spec.sync) : null, slots = colourSlots(spec.series);
    var opts = {
      title: spec.title,
      width: chartWidth(el),
      height: CHART_HEIGHT,
      scales: { x: { time: false } },
      axes: [
        { label: spec.x_label, incrs: spec.x_integer ? [1, 2, 5, 10, 20, 50, 100] : undefined },
        { label: spec.y_label, size: 70 }
      ],
      series: [{ label: spec.x_label }].concat(spec.series.map(function (s, i) { return seriesOptions(s, slots[i], spec.x.length); })),
      cursor: spec.sync ? { sync: { key: spec.sync } } : {},
      hooks: group ? {
        setCursor: [function (u) {
          var i = u.cursor.idx;
          if (group.applying || i == null || u.cursor.left < 0) return;
          bus(spec.sync).set(u.data[0][i], group.listener);
        }]
      } : {}
    };
    var rows = [spec.x].concat(spec.series.map(function (s) { return s.values; }));
    var plot = new uPlot(opts, rows, el);
    // uPlot's legend is a table whose series names are header cells: they head their rows
    Array.prototype.forEach.call(el.querySelectorAll(".u-legend th"), function (th) { th.setAttribute("scope", "row"); });
    if (group) group.plots.push(plot);
    el.dataset.rendered = "true";
    return plot;
  }

  // Model pictures open at a thumbnail's size; a click (or Enter) enlarges one.
  document.querySelectorAll("figure.picture img").forEach(function (img) {
    var fig = img.parentNode;
    img.tabIndex = 0;
    img.title = "Click to enlarge";
    function toggle() {
      var on = fig.classList.toggle("enlarged");
      img.title = on ? "Click to shrink" : "Click to enlarge";
    }
    img.addEventListener("click", toggle);
    img.addEventListener("keydown", function (e) { if (e.key === "Enter") toggle(); });
  });

  function fileName(title, ext) {
    var base = String(title || "chart").toLowerCase().replace(/[^a-z0-9]+/g, "-").replace(/^-+|-+$/g, "");
    return (base || "chart").slice(0, 120).replace(/-+$/, "") + "." + ext;
  }

  function download(href, name) {
    var a = document.createElement("a");
    a.href = href;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
  }

  function csvField(v) {
    var s = v === null || v === undefined ? "" : String(v);
    return /[",\n]/.test(s) ? '"' + s.replace(/"/g, '""') + '"' : s;
  }

  function chartCsv(spec) {
    var lines = [[spec.x_label].concat(spec.series.map(function (s) { return s.label; })).map(csvField).join(",")];
    for (var i = 0; i < spec.x.length; ++i)
      lines.push([spec.x[i]].concat(spec.series.map(function (s) { return s.values[i]; })).map(csvField).join(","));
    return lines.join("\n") + "\n";
  }

  // The plot canvas with the title above and the legend below, as one PNG.
  function chartPng(plot, spec) {
    var src = plot.ctx.canvas, ratio = src.width / plot.width;
    var pad = 10 * ratio, titleH = 26 * ratio, lineH = 18 * ratio;
    var out = document.createElement("canvas");
    out.width = src.width + 2 * pad;
    out.height = titleH + src.height + pad + lineH * spec.series.length + pad;
    var g = out.getContext("2d");
    g.fillStyle = "#ffffff";
    g.fillRect(0, 0, out.width, out.height);
    g.fillStyle = "#1d2330";
    g.font = "600 " + Math.round(14 * ratio) + "px system-ui, sans-serif";
    g.fillText(spec.title, pad, titleH - 8 * ratio);
    g.drawImage(src, pad, titleH);
    g.font = Math.round(12 * ratio) + "px system-ui, sans-serif";
    spec.series.forEach(function (s, i) {
      var y = titleH + src.height + pad + lineH * i;
      g.fillStyle = plot.series[i + 1].stroke();
      g.fillRect(pad, y + 4 * ratio, 22 * ratio, 3 * ratio);
      g.fillStyle = "#1d2330";
      g.fillText(s.label, pad + 30 * ratio, y + 10 * ratio);
    });
    return out.toDataURL("image/png");
  }

  var plots = [];
  document.querySelectorAll(".chart[data-chart]").forEach(function (el) {
    var spec = data.charts[el.dataset.chart];
    if (!spec) throw new Error("no data for chart " + el.dataset.chart);
    var plot = buildChart(el, spec);
    plots.push({ el: el, plot: plot });
    var box = el.closest(".chart-box"), section = el.closest("main > section");
    // files named by the structure (its section) and the chart's title
    var name = (section ? section.id.replace(/^structure-/, "") + " " : "") + spec.title;
    box.querySelector(".export-png").addEventListener("click", function () { download(chartPng(plot, spec), fileName(name, "png")); });
    box.querySelector(".export-csv").addEventListener("click", function () {
      var url = URL.createObjectURL(new Blob([chartCsv(spec)], { type: "text/csv" }));
      download(url, fileName(name, "csv"));
      setTimeout(function () { URL.revokeObjectURL(url); }, 1000);
    });
  });
  // Every table as CSV: one line per row, a spanning cell followed by empty ones.
  function tableCsv(table) {
    var lines = [];
    table.querySelectorAll("tr").forEach(function (tr) {
      var cells = [];
      tr.querySelectorAll("th, td").forEach(function (c) {
        cells.push(csvField(c.textContent.trim()));
        for (var k = 1; k < (c.colSpan || 1); ++k) cells.push("");
      });
      lines.push(cells.join(","));
    });
    return lines.join("\n") + "\n";
  }
  document.querySelectorAll(".export-table-csv").forEach(function (button) {
    var table = button.closest(".table-wrap").querySelector("table");
    button.addEventListener("click", function () {
      var section = table.closest("main > section");
      var caption = table.querySelector("caption");
      var name = (table.id || (section ? section.id : "table")) + (caption ? " " + caption.textContent.slice(0, 60) : "");
      var url = URL.createObjectURL(new Blob([tableCsv(table)], { type: "text/csv" }));
      download(url, fileName(name, "csv"));
      setTimeout(function () { URL.revokeObjectURL(url); }, 1000);
    });
  });

  function resizeCharts() {
    plots.forEach(function (p) { p.plot.setSize({ width: chartWidth(p.el), height: CHART_HEIGHT }); });
  }
  window.addEventListener("resize", resizeCharts);
  // A chart in a collapsed block is sized when the block opens; print opens
  // every block, so the PDF holds all of it.
  document.querySelectorAll("details").forEach(function (d) {
    d.addEventListener("toggle", function () {
      if (!d.open) return;
      plots.forEach(function (p) { if (d.contains(p.el)) p.plot.setSize({ width: chartWidth(p.el), height: CHART_HEIGHT }); });
    });
  });
  function openAll() {
    document.querySelectorAll("details").forEach(function (d) { d.open = true; });
    resizeCharts();
  }
  if (window.matchMedia) {
    var print = window.matchMedia("print");
    if (print.addEventListener) print.addEventListener("change", function (e) { if (e.matches) openAll(); else resizeCharts(); });
  }
  window.addEventListener("beforeprint", openAll);
  window.addEventListener("afterprint", resizeCharts);

  // ---- playback shared by players and views: play/pause, scrub, speed ----
  // frameTimes: simulated time of each frame; fps: frames per simulated second.
  function Transport(el, frameTimes, fps, show, syncKey) {
    var button = el.querySelector(".play"), scrub = el.querySelector(".scrub");
    var speedSelect = el.querySelector(".speed-select"), speedLabel = el.querySelector(".speed-label");
    var self = this, timer = null, index = 0;
    scrub.max = String(Math.max(0, frameTimes.length - 1));
    function speed() { return Number(speedSelect.value) || 1; }
    function label() { speedLabel.textContent = speed() + "\u00d7 real time"; }
    function stop() { clearInterval(timer); timer = null; button.textContent = "Play"; }
    function go(i, publish) {
      index = Math.max(0, Math.min(frameTimes.length - 1, i));
      scrub.value = String(index);
      show(index);
      if (publish && syncKey) bus(syncKey).set(frameTimes[index], self);
    }
    function start() {
      button.textContent = "Pause";
      // one frame every 1 / (fps * speed) s of real time: the simulated
      // time then runs at `speed` times real time
      timer = setInterval(function () { go((index + 1) % frameTimes.length, true); }, 1000 / (fps * speed()));
    }
    button.addEventListener("click", function () { if (timer) stop(); else start(); });
    scrub.addEventListener("input", function () { stop(); go(Number(scrub.value), true); });
    speedSelect.addEventListener("change", function () { label(); if (timer) { stop(); start(); } });
    this.apply = function (t) {  // from the bus: nearest frame, no echo
      var best = 0;
      for (var i = 1; i < frameTimes.length; ++i) if (Math.abs(frameTimes[i] - t) < Math.abs(frameTimes[best] - t)) best = i;
      go(best, false);
    };
    this.go = go;
    if (syncKey) bus(syncKey).listeners.push(this);
    label();
  }

  // ---- frame players ----
  document.querySelectorAll(".player[data-player]").forEach(function (el) {
    var p = data.players[el.dataset.player];
    if (!p) throw new Error("no frames for player " + el.dataset.player);
    var img = el.querySelector(".player-frame"), label = el.querySelector(".frame-label");
    var transport = new Transport(el, p.times, p.fps || 1, function (i) {
      img.src = p.frames[i];
      label.textContent = "frame " + (i + 1) + " / " + p.frames.length + ", t = " + p.times[i].toFixed(2) + " s";
      el.dataset.frame = String(i);
    }, p.sync);
    transport.go(0, false);
    el.dataset.ready = "true";
  });

  // The 3-D views (view3d.js, run next) share the time buses and playback.
  window.TensegrityReport = { data: data, bus: bus, Transport: Transport };
  if (!Object.keys(data.views || {}).length) document.body.dataset.reportReady = "true";
})();
