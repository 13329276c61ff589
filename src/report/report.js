// footnav report: the 3D view of the track and the page's self-check. No library, no network.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("track-data").textContent);
  var canvas = document.getElementById("view3d");
  var ctx = canvas.getContext("2d");
  var BG = [251, 251, 251];
  // The view: yaw about the up axis, pitch from the horizon, zoom about the centre.
  var view = { yaw: -0.6, pitch: 0.6, zoom: 1 };
  var pts = data.path, steps = data.steps, truth = data.truth || [], footprints = data.footprints || [];
  var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  [pts, truth, footprints].forEach(function (list) {
    for (var i = 0; i < list.length; i += 3)
      for (var k = 0; k < 3; ++k) {
        lo[k] = Math.min(lo[k], list[i + k]);
        hi[k] = Math.max(hi[k], list[i + k]);
      }
  });
  if (!isFinite(lo[0])) { lo = [-1, -1, 0]; hi = [1, 1, 0]; }
  var centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  var radius = Math.max(1, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);

  function project(x, y, z) {
    var dx = x - centre[0], dy = y - centre[1], dz = z - centre[2];
    var c = Math.cos(view.yaw), s = Math.sin(view.yaw);
    var rx = c * dx - s * dy, ry = s * dx + c * dy;  // turned about up
    var cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
    var sy = cp * dz - sp * ry;  // screen up
    var depth = sp * dz + cp * ry;
    var scale = view.zoom * Math.min(canvas.width, canvas.height) / (2.3 * radius);
    return [canvas.width / 2 + rx * scale, canvas.height / 2 - sy * scale, depth];
  }

  function heightColour(z) {
    var u = hi[2] > lo[2] ? (z - lo[2]) / (hi[2] - lo[2]) : 0.5;
    return "hsl(" + Math.round(220 - 200 * u) + ",75%,42%)";
  }

  function polyline(list, style, width, colourByHeight) {
    if (list.length < 6) return;
    ctx.lineWidth = width;
    var prev = project(list[0], list[1], list[2]);
    if (!colourByHeight) {
      ctx.strokeStyle = style;
      ctx.beginPath();
      ctx.moveTo(prev[0], prev[1]);
    }
    for (var i = 3; i < list.length; i += 3) {
      var p = project(list[i], list[i + 1], list[i + 2]);
      if (colourByHeight) {
        ctx.strokeStyle = heightColour(list[i + 2]);
        ctx.beginPath();
        ctx.moveTo(prev[0], prev[1]);
        ctx.lineTo(p[0], p[1]);
        ctx.stroke();
      } else {
        ctx.lineTo(p[0], p[1]);
      }
      prev = p;
    }
    if (!colourByHeight) ctx.stroke();
  }

  function niceStep(span) {
    var raw = span / 8, mag = Math.pow(10, Math.floor(Math.log10(raw))), r = raw / mag;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  }

  function draw() {
    ctx.fillStyle = "rgb(" + BG.join(",") + ")";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    // Ground grid at the lowest height, one line per round step.
    var step = niceStep(2 * radius);
    var g0 = [Math.floor((centre[0] - radius) / step) * step, Math.floor((centre[1] - radius) / step) * step];
    var g1 = [Math.ceil((centre[0] + radius) / step) * step, Math.ceil((centre[1] + radius) / step) * step];
    ctx.strokeStyle = "#e0e0e0";
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (var x = g0[0]; x <= g1[0] + 1e-9; x += step) {
      var a = project(x, g0[1], lo[2]), b = project(x, g1[1], lo[2]);
      ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    }
    for (var y = g0[1]; y <= g1[1] + 1e-9; y += step) {
      var c = project(g0[0], y, lo[2]), d = project(g1[0], y, lo[2]);
      ctx.moveTo(c[0], c[1]); ctx.lineTo(d[0], d[1]);
    }
    ctx.stroke();
    // Axes from the grid's corner: east red, north green, up blue.
    var o = [g0[0], g0[1], lo[2]], len = 2 * step;
    [[len, 0, 0, "#c33", "E"], [0, len, 0, "#3a3", "N"], [0, 0, len, "#33c", "Up"]].forEach(function (ax) {
      var p0 = project(o[0], o[1], o[2]), p1 = project(o[0] + ax[0], o[1] + ax[1], o[2] + ax[2]);
      ctx.strokeStyle = ax[3]; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(p0[0], p0[1]); ctx.lineTo(p1[0], p1[1]); ctx.stroke();
      ctx.fillStyle = ax[3]; ctx.font = "12px sans-serif"; ctx.fillText(ax[4], p1[0] + 3, p1[1] - 3);
    });
    ctx.setLineDash([5, 3]);
    polyline(truth, "#888", 1.2, false);
    ctx.setLineDash([]);
    polyline(pts, null, 1.6, true);
    ctx.fillStyle = "rgba(20,40,80,0.6)";
    for (var i = 0; i < steps.length; i += 3) {
      var s = project(steps[i], steps[i + 1], steps[i + 2]);
      ctx.fillRect(s[0] - 1.5, s[1] - 1.5, 3, 3);
    }
    ctx.strokeStyle = "#8a2be2"; ctx.lineWidth = 1.3;
    for (var f = 0; f < footprints.length; f += 3) {
      var q = project(footprints[f], footprints[f + 1], footprints[f + 2]);
      ctx.strokeRect(q[0] - 3.5, q[1] - 3.5, 7, 7);
    }
    if (pts.length >= 3) {
      var st = project(pts[0], pts[1], pts[2]), en = project(pts[pts.length - 3], pts[pts.length - 2], pts[pts.length - 1]);
      ctx.fillStyle = "#2a2"; ctx.beginPath(); ctx.arc(st[0], st[1], 6, 0, 2 * Math.PI); ctx.fill();
      ctx.fillStyle = "#d22"; ctx.fillRect(en[0] - 5, en[1] - 5, 10, 10);
    }
    ctx.fillStyle = "#555"; ctx.font = "12px sans-serif";
    ctx.fillText("grid " + step + " m; drag to rotate, wheel to zoom, double-click to reset", 8, canvas.height - 8);
  }

  var drag = null;
  canvas.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", function () { drag = null; });
  window.addEventListener("mousemove", function (e) {
    if (!drag) return;
    view.yaw -= (e.clientX - drag[0]) * 0.01;
    view.pitch = Math.max(-1.55, Math.min(1.55, view.pitch + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    view.zoom = Math.max(0.2, Math.min(50, view.zoom * Math.exp(-e.deltaY * 0.001)));
    draw();
  }, { passive: false });
  canvas.addEventListener("dblclick", function () { view = { yaw: -0.6, pitch: 0.6, zoom: 1 }; draw(); });
  draw();

  // Self-check: what the page shows, counted from the page itself.
  function inkedPixels() {
    var img = ctx.getImageData(0, 0, canvas.width, canvas.height).data, n = 0;
    for (var i = 0; i < img.length; i += 4)
      if (Math.abs(img[i] - BG[0]) + Math.abs(img[i + 1] - BG[1]) + Math.abs(img[i + 2] - BG[2]) > 30) ++n;
    return n;
  }
  // Points of a drawn series and the largest vertical step between two of them in one stroke.
  function series(selector) {
    var out = { points: 0, strokes: 0, max_jump_px: 0 };
    document.querySelectorAll(selector).forEach(function (path) {
      var prev = null;
      (path.getAttribute("d").match(/[ML][^ML]+/g) || []).forEach(function (cmd) {
        var xy = cmd.slice(1).split(",").map(Number);
        if (cmd[0] === "M") { ++out.strokes; prev = null; }
        if (prev) out.max_jump_px = Math.max(out.max_jump_px, Math.abs(xy[1] - prev[1]));
        prev = xy;
        ++out.points;
      });
    });
    return out;
  }
  function text(selector) {
    var e = document.querySelector(selector);
    return e ? e.textContent : "";
  }
  // The gait section: strides it was given against rows, bars and histogram counts it drew.
  function gaitCheck() {
    var section = document.getElementById("gait-section");
    if (!section) return { present: false };
    function binCount(id) {
      var n = 0;
      document.querySelectorAll("#" + id + " rect.bin").forEach(function (r) { n += Number(r.getAttribute("data-count")); });
      return { bins: document.querySelectorAll("#" + id + " rect.bin").length, strides: n };
    }
    return {
      present: true,
      strides: Number(section.getAttribute("data-strides")),
      stride_rows: section.querySelectorAll("#strides tbody tr").length,
      summary_rows: section.querySelectorAll("#gait-summary tbody tr").length,
      walk_rows: section.querySelectorAll("#gait-summary tbody tr[data-bout='0']").length,
      stance_bars: section.querySelectorAll("#stance-swing .stance-bar").length,
      swing_bars: section.querySelectorAll("#stance-swing .swing-bar").length,
      parameter_plots: section.querySelectorAll("svg.stride-parameter").length,
      stride_length_points: series("#gait-stride_length_m path.stride-points").strokes,
      stride_length_hist: binCount("hist-stride-length"),
      stride_time_hist: binCount("hist-stride-time")
    };
  }
  var summary = document.getElementById("summary");
  var check = {
    step_markers: document.querySelectorAll("#topview .step-marker").length,
    summary_steps: Number(summary.getAttribute("data-steps")),
    step_rows: document.querySelectorAll("#steps tbody tr").length,
    start_markers: document.querySelectorAll("#topview .start-marker").length,
    end_markers: document.querySelectorAll("#topview .end-marker").length,
    svg_plots: document.querySelectorAll("svg.plot").length,
    canvas_inked_pixels: inkedPixels(),
    canvas_pixels: canvas.width * canvas.height,
    heading: series("#heading path.fused"),
    compass: series("#heading path.compass"),
    gait: series("#gait path.accel, #gait path.gyro, #gait path.statistic"),
    gait_title: text("#gait .gait-title"),
    footprints: document.querySelectorAll("#topview .footprint").length,
    gait_section: gaitCheck(),
    summary_rows: Array.prototype.map.call(document.querySelectorAll("#summary td:first-child"),
                                           function (td) { return td.textContent; })
  };
  check.ok = check.step_markers === check.summary_steps && check.step_rows === check.summary_steps &&
    check.start_markers === 1 && check.end_markers === 1 && check.canvas_inked_pixels > 500;
  document.getElementById("selfcheck").textContent = JSON.stringify(check);
})();
