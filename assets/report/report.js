// Builds the report's charts (uPlot) and frame players from the JSON block
// #report-data. Charts of one sync group share the cursor; drag to zoom,
// double-click to reset; hover shows values in the legend.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("report-data").textContent);
  var palette = ["#0b5cad", "#d1495b", "#2a9d8f", "#e9a03b", "#6a4c93", "#3d5a80", "#8a5a00", "#43aa8b", "#f3722c", "#577590"];

  // Markers only where they help: point series and short series.
  function seriesOptions(s, i, count) {
    var color = s.color || palette[i % palette.length];
    var o = { label: s.label, stroke: color, width: 1.5, spanGaps: false };
    if (s.style === "dashed") o.dash = [6, 4];
    if (s.style === "step") o.paths = uPlot.paths.stepped({ align: 1 });
    o.points = { show: s.style === "points" || count <= 40, size: 5 };
    return o;
  }

  function buildChart(el, spec) {
    var width = Math.max(320, el.clientWidth || 460);
    var opts = {
      title: spec.title,
      width: width,
      height: 260,
      scales: { x: { time: false } },
      axes: [
        { label: spec.x_label, incrs: spec.x_integer ? [1, 2, 5, 10, 20, 50, 100] : undefined },
        { label: spec.y_label, size: 70 }
      ],
      series: [{ label: spec.x_label }].concat(spec.series.map(function (s, i) { return seriesOptions(s, i, spec.x.length); })),
      cursor: spec.sync ? { sync: { key: spec.sync } } : {}
    };
    var rows = [spec.x].concat(spec.series.map(function (s) { return s.values; }));
    var plot = new uPlot(opts, rows, el);
    el.dataset.rendered = "true";
    return plot;
  }

  var plots = [];
  document.querySelectorAll(".chart[data-chart]").forEach(function (el) {
    var spec = data.charts[el.dataset.chart];
    if (!spec) throw new Error("no data for chart " + el.dataset.chart);
    plots.push({ el: el, plot: buildChart(el, spec) });
  });
  window.addEventListener("resize", function () {
    plots.forEach(function (p) { p.plot.setSize({ width: Math.max(320, p.el.clientWidth), height: 260 }); });
  });

  // Frame players: play, pause, scrub over the embedded PNG sequence.
  document.querySelectorAll(".player[data-player]").forEach(function (el) {
    var p = data.players[el.dataset.player];
    if (!p) throw new Error("no frames for player " + el.dataset.player);
    var img = el.querySelector(".player-frame"), button = el.querySelector(".play");
    var scrub = el.querySelector(".scrub"), label = el.querySelector(".frame-label");
    var index = 0, timer = null;
    function show(i) {
      index = i;
      img.src = p.frames[i];
      scrub.value = String(i);
      label.textContent = "frame " + (i + 1) + " / " + p.frames.length + ", t \u2248 " + p.times[i].toFixed(2) + " s";
    }
    function stop() { clearInterval(timer); timer = null; button.textContent = "Play"; }
    button.addEventListener("click", function () {
      if (timer) { stop(); return; }
      button.textContent = "Pause";
      timer = setInterval(function () { show((index + 1) % p.frames.length); }, 80);
    });
    scrub.addEventListener("input", function () { stop(); show(Number(scrub.value)); });
    show(0);
    el.dataset.ready = "true";
  });
  document.body.dataset.reportReady = "true";
})();
