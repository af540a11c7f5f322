// The styles and scripts of the HTML reports, inlined into every page (no network, no external
// file). The player keeps each frame's work proportional to the markers: the clips are typed
// arrays read in place, the error curve is drawn once per resize into an offscreen canvas
// (decimated to min/max per pixel column) and each frame only copies it and adds the cursor.
#include "html.hpp"

namespace fetrans::report_detail {

const char* const kPageCss = R"CSS(
:root { --ink: #1d2327; --muted: #5b6770; --rule: #d8dde1; --panel: #fbfcfd; }
* { box-sizing: border-box; }
body { margin: 0 auto; max-width: 1200px; padding: 16px 24px 48px; color: var(--ink);
  font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; }
h1 { font-size: 20px; margin: 8px 0 2px; }
h2 { font-size: 15px; margin: 24px 0 8px; }
.sub, .hint { color: var(--muted); margin: 0; }
.hint { font-size: 12px; margin-top: 4px; }
canvas { display: block; width: 100%; background: var(--panel); border: 1px solid var(--rule); }
#curve { cursor: crosshair; touch-action: none; }
.controls { display: flex; gap: 12px; align-items: center; margin-top: 8px; flex-wrap: wrap; }
.controls input[type=range] { flex: 1; min-width: 200px; }
#readout { font-variant-numeric: tabular-nums; color: var(--muted); min-width: 22em; }
button { font: inherit; padding: 3px 14px; }
table { border-collapse: collapse; }
th, td { padding: 3px 10px; border-bottom: 1px solid var(--rule); text-align: left; }
table.results td { text-align: right; font-variant-numeric: tabular-nums; }
#bar-chart .grid { stroke: var(--rule); }
#bar-chart .whisker { stroke: var(--ink); stroke-width: 1.2; }
#bar-chart text { font-size: 11px; fill: var(--muted); }
.legend { list-style: none; padding: 0; display: flex; gap: 16px; flex-wrap: wrap; }
.legend span { display: inline-block; width: 12px; height: 12px; margin-right: 6px; vertical-align: -1px; }
pre { background: var(--panel); border: 1px solid var(--rule); padding: 8px; overflow: auto; max-height: 420px; }
#fetrans-errors { color: #b00020; }
)CSS";

// Runs first: every uncaught error and console.error is kept, counted on <body data-errors>
// and listed in #fetrans-errors, so a headless browser test can see them in the DOM.
const char* const kErrorTrapScript = R"JS(
(function () {
  var errors = [];
  function show() {
    if (document.body) document.body.setAttribute('data-errors', String(errors.length));
    var list = document.getElementById('fetrans-errors');
    if (list) { list.textContent = errors.join('\n'); list.hidden = errors.length === 0; }
  }
  function record(message) { errors.push(String(message)); show(); }
  window.addEventListener('error', function (e) {
    record('error: ' + (e.message || e.type) + (e.lineno ? ' (line ' + e.lineno + ')' : ''));
  });
  window.addEventListener('unhandledrejection', function (e) { record('unhandled rejection: ' + e.reason); });
  var original = console.error;
  console.error = function () {
    record('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
  window.fetransStatus = function (status, extra) {
    show();
    document.body.setAttribute('data-status', status);
    for (var key in extra || {}) document.body.setAttribute('data-' + key, String(extra[key]));
  };
})();
)JS";

const char* const kPlayerScript = R"JS(
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('fetrans-data').textContent);
  var F = D.frames, M = D.markers.length, dims = D.dims, fps = D.fps;
  var colours = { input: '#5b6770', output: '#0072b2', truth: '#d55e00' };
  function typed(values) {
    var a = new Float32Array(values.length);
    for (var i = 0; i < values.length; ++i) a[i] = values[i] === null ? NaN : values[i];
    return a;
  }
  // origin[column] + quantum · k for each little-endian int16 k; −32768 is a gap.
  function decode(v) {
    var bytes = atob(v.data), n = bytes.length >> 1, cols = v.origin.length, q = v.quantum;
    var out = new Float32Array(n);
    for (var i = 0, c = 0; i < n; ++i) {
      var k = bytes.charCodeAt(2 * i) | (bytes.charCodeAt(2 * i + 1) << 8);
      if (k >= 32768) k -= 65536;
      out[i] = k === -32768 ? NaN : v.origin[c] + q * k;
      if (++c === cols) c = 0;
    }
    return out;
  }
  var clips = D.clips.map(function (c) { return { name: c.name, role: c.role, data: decode(c.values) }; });
  D.clips = null;  // the encoded text is no longer needed
  var error = typed(D.error);
  var links = D.links, labels = D.labels;
  var input = clips[0];

  // Per view, the box every clip stays in over the whole take (computed once).
  var views = D.views.map(function (v) {
    var box = [Infinity, -Infinity, Infinity, -Infinity];
    clips.forEach(function (c) {
      for (var k = 0; k < F * M; ++k) {
        var x = v.right_sign * c.data[k * dims + v.right_axis], y = v.up_sign * c.data[k * dims + v.up_axis];
        if (x === x && y === y) {
          if (x < box[0]) box[0] = x; if (x > box[1]) box[1] = x;
          if (y < box[2]) box[2] = y; if (y > box[3]) box[3] = y;
        }
      }
    });
    if (!(box[1] > box[0])) box = [box[0] - 1 || -1, box[0] + 1 || 1, box[2] - 1 || -1, box[2] + 1 || 1];
    if (!(box[3] > box[2])) box = [box[0], box[1], box[2] - 1 || -1, box[2] + 1 || 1];
    return { name: v.name, r: v.right_axis, u: v.up_axis, rs: v.right_sign, us: v.up_sign, box: box };
  });

  var canvas = document.getElementById('views'), ctx = canvas.getContext('2d');
  var curve = document.getElementById('curve'), cctx = curve.getContext('2d');
  var scrub = document.getElementById('scrub'), readout = document.getElementById('readout');
  var playButton = document.getElementById('play'), speedSelect = document.getElementById('speed');
  var dpr = 1, layout = null, curveBase = null, plot = null;
  var CAPTION = 20, PAD = 10, LABEL_ROW = 26;

  function computeLayout() {
    dpr = window.devicePixelRatio || 1;
    var width = Math.max(320, canvas.clientWidth || 960);
    var columnWidth = width / clips.length;
    var scale = Infinity;
    views.forEach(function (v) { scale = Math.min(scale, (columnWidth - 2 * PAD) / (v.box[1] - v.box[0])); });
    var heightOf = function (s) {
      return views.reduce(function (h, v) { return h + (v.box[3] - v.box[2]) * s + 2 * PAD + CAPTION; }, 0);
    };
    var limit = Math.max(240, 0.7 * (window.innerHeight || 800));
    if (heightOf(scale) > limit) scale *= (limit - views.length * (2 * PAD + CAPTION)) / (heightOf(scale) - views.length * (2 * PAD + CAPTION));
    var height = Math.ceil(heightOf(scale));
    canvas.width = Math.round(width * dpr); canvas.height = Math.round(height * dpr);
    canvas.style.height = height + 'px';
    var rows = [], y = 0;
    views.forEach(function (v) {
      var h = (v.box[3] - v.box[2]) * scale + 2 * PAD + CAPTION;
      rows.push({ view: v, top: y, height: h });
      y += h;
    });
    layout = { width: width, columnWidth: columnWidth, scale: scale, rows: rows };
  }

  // One path for the links and one for the markers: a few canvas calls per clip and view.
  function drawFigure(data, frame, view, left, top, colour, alpha) {
    var base = frame * M * dims, s = layout.scale, box = view.box;
    var ox = left + (layout.columnWidth - (box[1] - box[0]) * s) / 2, oy = top + CAPTION + PAD;
    function px(m) { return ox + (view.rs * data[base + m * dims + view.r] - box[0]) * s; }
    function py(m) { return oy + (box[3] - view.us * data[base + m * dims + view.u]) * s; }
    ctx.globalAlpha = alpha;
    ctx.strokeStyle = colour; ctx.lineWidth = 1;
    ctx.beginPath();
    for (var l = 0; l < links.length; ++l) {
      var a = links[l][0], b = links[l][1];
      var xa = px(a), ya = py(a), xb = px(b), yb = py(b);
      if (xa === xa && ya === ya && xb === xb && yb === yb) { ctx.moveTo(xa, ya); ctx.lineTo(xb, yb); }
    }
    ctx.stroke();
    ctx.fillStyle = colour;
    ctx.beginPath();
    for (var m = 0; m < M; ++m) {
      var x = px(m), y = py(m);
      if (x === x && y === y) ctx.rect(x - 1.5, y - 1.5, 3, 3);
    }
    ctx.fill();
    ctx.globalAlpha = 1;
  }

  var ghost = true;
  function drawViews(frame) {
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fbfcfd';
    ctx.fillRect(0, 0, layout.width, canvas.height / dpr);
    ctx.font = '12px system-ui, sans-serif';
    layout.rows.forEach(function (row) {
      clips.forEach(function (clip, c) {
        var left = c * layout.columnWidth;
        ctx.fillStyle = '#5b6770';
        ctx.fillText(clip.name + ', ' + row.view.name, left + PAD, row.top + 15);
        if (ghost && c > 0) drawFigure(input.data, frame, row.view, left, row.top, colours.input, 0.25);
        drawFigure(clip.data, frame, row.view, left, row.top, colours[clip.role] || '#000', 1);
      });
      ctx.strokeStyle = '#d8dde1';
      ctx.beginPath(); ctx.moveTo(0, row.top + 0.5); ctx.lineTo(layout.width, row.top + 0.5); ctx.stroke();
    });
    for (var c = 1; c < clips.length; ++c) {
      ctx.beginPath(); ctx.moveTo(c * layout.columnWidth + 0.5, 0); ctx.lineTo(c * layout.columnWidth + 0.5, canvas.height / dpr); ctx.stroke();
    }
  }

  // The curve and the phones, drawn once per resize: per pixel column the min and max of the
  // frames under it, so a long take costs no more than a short one.
  function drawCurveBase() {
    var width = Math.max(320, curve.clientWidth || 960), height = 200;
    curve.width = Math.round(width * dpr); curve.height = Math.round(height * dpr);
    curve.style.height = height + 'px';
    curveBase = document.createElement('canvas');
    curveBase.width = curve.width; curveBase.height = curve.height;
    var g = curveBase.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    var labelRows = labels.length > 0 ? LABEL_ROW : 0;
    plot = { left: 48, right: width - 12, top: 10, bottom: height - 22 - labelRows };
    var top = 0;
    for (var t = 0; t < F; ++t) if (error[t] > top) top = error[t];
    // About four grid lines at 1, 2 or 5 × 10^k mm.
    var tick = Math.pow(10, Math.floor(Math.log10(top > 0 ? top / 4 : 0.25)));
    if (top / tick > 20) tick *= 5; else if (top / tick > 8) tick *= 2;
    top = Math.max(tick, Math.ceil(top / tick) * tick);
    var w = plot.right - plot.left, h = plot.bottom - plot.top;
    g.fillStyle = '#fbfcfd'; g.fillRect(0, 0, width, height);
    g.strokeStyle = '#d8dde1'; g.fillStyle = '#5b6770'; g.font = '11px system-ui, sans-serif';
    g.textAlign = 'right';
    for (var i = 0; i * tick <= top + 1e-9; ++i) {
      var y = plot.bottom - h * i * tick / top;
      g.beginPath(); g.moveTo(plot.left, y + 0.5); g.lineTo(plot.right, y + 0.5); g.stroke();
      g.fillText(+(i * tick).toFixed(6) + '', plot.left - 4, y + 4);
    }
    g.textAlign = 'center';
    var seconds = F / fps, step = Math.pow(10, Math.floor(Math.log10(Math.max(seconds, 1e-3) / 5)));
    if (seconds / step > 10) step *= 2; if (seconds / step > 10) step *= 2.5;
    for (var s = 0; s <= seconds + 1e-9; s += step)
      g.fillText((+s.toFixed(3)) + ' s', plot.left + w * s * fps / Math.max(F - 1, 1), plot.bottom + 14);
    g.strokeStyle = '#0072b2'; g.lineWidth = 1.25;
    g.beginPath();
    var yOf = function (v) { return plot.bottom - h * v / top; };
    if (F <= w) {
      var started = false;
      for (var f = 0; f < F; ++f) {
        var x = plot.left + w * f / Math.max(F - 1, 1), v = error[f];
        if (v === v) { if (started) g.lineTo(x, yOf(v)); else g.moveTo(x, yOf(v)); started = true; } else started = false;
      }
    } else {
      for (var px = 0; px < w; ++px) {
        var first = Math.floor(px * F / w), last = Math.max(first + 1, Math.floor((px + 1) * F / w));
        var lo = Infinity, hi = -Infinity;
        for (var k = first; k < last && k < F; ++k) if (error[k] === error[k]) { lo = Math.min(lo, error[k]); hi = Math.max(hi, error[k]); }
        if (hi >= lo) { g.moveTo(plot.left + px + 0.5, yOf(hi) - 0.5); g.lineTo(plot.left + px + 0.5, yOf(lo) + 0.5); }
      }
    }
    g.stroke();
    if (labelRows) {
      var y0 = height - labelRows + 2;
      g.font = '11px system-ui, sans-serif'; g.textAlign = 'center'; g.lineWidth = 1;
      labels.forEach(function (interval, n) {
        var x0 = Math.min(plot.right, plot.left + w * interval.start * fps / Math.max(F - 1, 1));
        var x1 = Math.min(plot.right, plot.left + w * interval.end * fps / Math.max(F - 1, 1));
        g.fillStyle = n % 2 ? '#e8eef3' : '#dde6ee';
        g.fillRect(x0, y0, Math.max(1, x1 - x0), labelRows - 6);
        if (x1 - x0 > g.measureText(interval.label).width + 4) {
          g.fillStyle = '#1d2327';
          g.fillText(interval.label, (x0 + x1) / 2, y0 + 14);
        }
      });
    }
  }

  function labelAt(seconds) {
    var lo = 0, hi = labels.length - 1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (labels[mid].end <= seconds) lo = mid + 1;
      else if (labels[mid].start > seconds) hi = mid - 1;
      else return labels[mid].label;
    }
    return '';
  }

  var frame = 0, playing = false, speed = 1, position = 0, last = null, drawn = 0;
  // #selftest (the browser test) plays on timers: headless Chromium under a virtual time
  // budget never fires requestAnimationFrame.
  var selftest = /selftest/.test(location.hash);
  var schedule = selftest ? function (f) { setTimeout(function () { f(performance.now()); }, 16); }
                          : function (f) { requestAnimationFrame(f); };
  function show(f) {
    frame = f;
    drawViews(f);
    cctx.setTransform(1, 0, 0, 1, 0, 0);
    cctx.drawImage(curveBase, 0, 0);
    cctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    var x = plot.left + (plot.right - plot.left) * f / Math.max(F - 1, 1);
    cctx.strokeStyle = '#d55e00'; cctx.lineWidth = 1.5;
    cctx.beginPath(); cctx.moveTo(x, plot.top); cctx.lineTo(x, plot.bottom); cctx.stroke();
    scrub.value = String(f);
    var phone = labelAt(f / fps), e = error[f];
    readout.textContent = 'frame ' + (f + 1) + ' / ' + F + '   ' + (f / fps).toFixed(2) + ' s   ' +
      (e === e ? e.toFixed(2) + ' mm' : '– mm') + (phone ? '   ' + phone : '');
    ++drawn;
  }
  function seek(f) {
    f = Math.max(0, Math.min(F - 1, Math.round(f)));
    position = f / fps;
    show(f);
  }
  function tick(now) {
    if (!playing) return;
    if (last !== null) position += (now - last) / 1000 * speed;
    last = now;
    if (position * fps >= F) position = 0;  // loop
    var f = Math.min(F - 1, Math.floor(position * fps));
    if (f !== frame) show(f);
    if (selftest && drawn === 12) finishSelftest();
    else schedule(tick);
  }
  // After a few frames of playback: pause, scrub to the last frame, check the readout.
  function finishSelftest() {
    setPlaying(false);
    scrub.value = String(F - 1);
    scrub.dispatchEvent(new Event('input'));
    var ok = frame === F - 1 && readout.textContent.indexOf('frame ' + F + ' / ' + F) === 0;
    fetransStatus(ok ? 'rendered' : 'selftest failed', { 'frames-drawn': drawn, 'seek': ok ? 'ok' : readout.textContent });
  }
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    last = null;
    if (on) schedule(tick);
  }

  playButton.addEventListener('click', function () { setPlaying(!playing); });
  speedSelect.addEventListener('change', function () { speed = parseFloat(speedSelect.value) || 1; });
  scrub.addEventListener('input', function () { seek(parseInt(scrub.value, 10)); });
  function curveSeek(e) {
    var r = curve.getBoundingClientRect();
    seek((e.clientX - r.left - plot.left) / (plot.right - plot.left) * (F - 1));
  }
  curve.addEventListener('pointerdown', function (e) { curve.setPointerCapture(e.pointerId); curveSeek(e); });
  curve.addEventListener('pointermove', function (e) { if (e.buttons) curveSeek(e); });
  document.addEventListener('keydown', function (e) {
    // Controls handle their own keys (space on a focused Play button would toggle twice).
    if (e.target && /^(SELECT|INPUT|BUTTON)$/.test(e.target.tagName)) return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); }
    else if (e.key === 'ArrowRight') { setPlaying(false); seek(frame + 1); }
    else if (e.key === 'ArrowLeft') { setPlaying(false); seek(frame - 1); }
  });
  var resizeTimer = null;
  window.addEventListener('resize', function () {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(function () { computeLayout(); drawCurveBase(); show(frame); }, 100);
  });

  computeLayout();
  drawCurveBase();
  show(0);
  // The test's proof that the player drew something: pixels that differ from the background.
  var pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data, inked = 0;
  for (var p = 0; p < pixels.length; p += 16)
    if (Math.abs(pixels[p] - 251) + Math.abs(pixels[p + 1] - 252) + Math.abs(pixels[p + 2] - 253) > 24) ++inked;
  fetransStatus(selftest ? 'playing' : 'rendered', { 'inked-pixels': inked, 'frames-drawn': drawn });
  if (selftest || /autoplay/.test(location.hash)) setPlaying(true);
})();
)JS";

const char* const kEvaluationScript = R"JS(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('fetrans-data').textContent);
  var bars = document.querySelectorAll('#bar-chart rect.bar').length;
  fetransStatus('rendered', { 'bars': bars, 'models': data.models.length });
})();
)JS";

}  // namespace fetrans::report_detail
