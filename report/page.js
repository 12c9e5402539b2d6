/* simspace report.html: the page, drawn from the data the program embedded (#simspace-data)
   with uPlot (plots), d3-geo and topojson-client (the map). Nothing is fetched. */
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("simspace-data").textContent);
  var land = JSON.parse(document.getElementById("simspace-land").textContent);
  var root = document.getElementById("report");
  var summary = data.summary || {};
  var optimisation = summary.design_variables ? summary
    : (summary.trajectory && summary.trajectory.design_variables ? summary.trajectory : null);
  var colours = ["#0b5cad", "#d1242f", "#1a7f37", "#8250df"];

  function el(tag, text, cls) {
    var e = document.createElement(tag);
    if (text !== undefined && text !== null) e.textContent = text;
    if (cls) e.className = cls;
    return e;
  }
  function heading(title) { root.appendChild(el("h2", title)); }
  function num(v, digits) {
    return typeof v === "number" && isFinite(v) ? v.toFixed(digits) : (v === null || v === undefined ? "-" : String(v));
  }
  /* A table: headers, then rows of cells (a string cell is left-aligned text). */
  function table(headers, rows) {
    var t = el("table"), tr = el("tr");
    headers.forEach(function (h, i) { tr.appendChild(el("th", h, i === 0 ? "text" : "")); });
    t.appendChild(tr);
    rows.forEach(function (row) {
      var r = el("tr");
      row.forEach(function (c) { r.appendChild(el("td", c, typeof c === "string" && !/^[-0-9.]/.test(c) ? "text" : "")); });
      t.appendChild(r);
    });
    root.appendChild(t);
  }

  function header() {
    root.appendChild(el("h1", summary.mission || (optimisation ? "Optimisation " + (optimisation.problem || "") : data.folder)));
    var parts = [];
    if (summary.dof) parts.push(summary.dof + "-DOF");
    if (summary.status) parts.push(summary.status + (summary.message ? ": " + summary.message : ""));
    if (typeof summary.final_time_s === "number") parts.push("final time " + num(summary.final_time_s, 2) + " s");
    root.appendChild(el("p", parts.join(" \u00b7 ") || "output folder " + data.folder, "subtitle"));
  }

  function eventsTable() {
    if (!summary.events || !summary.events.length) return;
    heading("Phases and events");
    table(["phase", "event", "t [s]", "altitude [km]", "downrange [km]", "v inertial [m/s]", "gamma [deg]", "mass [kg]"],
      summary.events.map(function (e) {
        var s = e.state || {};
        return [e.phase, e.event, num(e.t_s, 3), num(s.altitude_m / 1000, 3), num(s.downrange_m / 1000, 3),
                num(s["v_inertial_m/s"], 2), num(s.gamma_inertial_deg, 3), num(s.mass_kg, 1)];
      }));
  }

  function vehicleTables() {
    var maxima = summary.maxima || {};
    var names = Object.keys(maxima).filter(function (k) { return maxima[k]; });
    if (names.length) {
      heading("Maxima");
      table(["quantity", "value", "unit", "t [s]", "phase"], names.map(function (k) {
        var m = maxima[k];
        return [k.replace(/_/g, " "), num(m.value, 4), m.unit, num(m.t_s, 2), m.phase];
      }));
    }
    var prop = summary.propellant_left_kg || {};
    if (Object.keys(prop).length) {
      heading("Vehicle: propellant left");
      table(["stage", "propellant left [kg]"], Object.keys(prop).map(function (k) { return [k, num(prop[k], 2)]; }));
    }
  }

  function orbitTable() {
    var o = summary.final_orbit;
    if (!o) return;
    heading("Final orbit");
    table(["element", "value"], [
      ["perigee altitude [km]", num(o.perigee_altitude_m / 1000, 3)], ["apogee altitude [km]", num(o.apogee_altitude_m / 1000, 3)],
      ["semi-major axis [km]", num(o.semi_major_axis_m / 1000, 3)], ["eccentricity", num(o.eccentricity, 6)],
      ["inclination [deg]", num(o.inclination_deg, 4)], ["RAAN [deg]", num(o.raan_deg, 4)],
      ["argument of perigee [deg]", num(o.arg_perigee_deg, 4)], ["true anomaly [deg]", num(o.true_anomaly_deg, 4)]]);
  }

  /* A uPlot plugin drawing a vertical line and label at each line's x ({x, label, colour}). */
  function markerLines(lines) {
    return { hooks: { draw: [function (u) {
      var ctx = u.ctx, top = u.bbox.top, bottom = u.bbox.top + u.bbox.height;
      ctx.save();
      ctx.fillStyle = "#444";
      ctx.font = Math.round(10 * devicePixelRatio) + "px sans-serif";
      ctx.textAlign = "left";  /* uPlot leaves the y axis's "right" set: labels would run upwards */
      ctx.setLineDash([4, 4]);
      lines.forEach(function (l) {
        var x = u.valToPos(l.x, "x", true);
        if (!(x >= u.bbox.left && x <= u.bbox.left + u.bbox.width)) return;
        ctx.strokeStyle = l.colour || "rgba(90, 90, 90, 0.55)";
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, bottom); ctx.stroke();
        ctx.save(); ctx.translate(x + 3, top + 4); ctx.rotate(Math.PI / 2); ctx.fillText(l.label, 0, 0); ctx.restore();
      });
      ctx.restore();
    }] } };
  }
  function eventLines(events) {
    return events.map(function (e) { return { x: e.t_s, label: e.event }; });
  }
  function plotWidth() { return Math.max(360, Math.min(620, root.clientWidth - 24)); }

  function scaled(values, factor) {
    return values.map(function (v) { return v === null ? null : v * factor; });
  }

  /* One plot of `spec`'s series (column, factor, label) of `cols` against `x`. */
  function plot(container, spec, cols, x, xLabel, markers) {
    var div = el("div", null, "plot");
    container.appendChild(div);
    var series = spec.series.filter(function (s) { return cols[s[0]]; });
    if (!series.length) { container.removeChild(div); return; }
    var opts = {
      title: spec.title, width: plotWidth(), height: 260,
      scales: { x: { time: false } },
      series: [{ label: xLabel }].concat(series.map(function (s, i) {
        return { label: s[2], stroke: colours[i % colours.length], width: 1.5 };
      })),
      axes: [{ label: xLabel }, { label: spec.unit }],
      plugins: markers ? [markerLines(eventLines(markers))] : []
    };
    var ys = series.map(function (s) { return scaled(cols[s[0]], s[1]); });
    new uPlot(opts, [x].concat(ys), div);
  }

  function timePlots() {
    if (!data.trajectory || !data.trajectory.columns.t) return;
    heading("Flight against time");
    var grid = el("div", null, "plots");
    root.appendChild(grid);
    var cols = data.trajectory.columns;
    var t = cols.t, events = (summary.events || []).filter(function (e) { return typeof e.t_s === "number"; });
    [{ title: "Altitude", unit: "km", series: [["altitude", 1e-3, "altitude"]] },
     { title: "Speeds", unit: "m/s", series: [["v_inertial", 1, "inertial"], ["v_relative", 1, "earth-relative"]] },
     { title: "Flight-path angle", unit: "deg", series: [["gamma_inertial", 1, "inertial"], ["gamma_relative", 1, "earth-relative"]] },
     { title: "Dynamic pressure", unit: "kPa", series: [["qbar", 1e-3, "qbar"]] },
     { title: "Axial load factor", unit: "g0", series: [["axial_load_factor", 1, "axial load factor"]] },
     { title: "Mass", unit: "t", series: [["mass", 1e-3, "mass"]] },
     { title: "Angle of attack", unit: "deg", series: [["alpha", 1, "alpha"], ["alpha_total", 1, "total incidence"]] }
    ].forEach(function (spec) { plot(grid, spec, cols, t, "t [s]", events); });
    if (cols.downrange && cols.altitude) {
      heading("Altitude against downrange");
      var g = el("div", null, "plots");
      root.appendChild(g);
      plot(g, { title: "Altitude against downrange", unit: "km", series: [["altitude", 1e-3, "altitude"]] }, cols,
           scaled(cols.downrange, 1e-3), "downrange [km]", null);
    }
  }

  /* The ground-track features by what they draw: the track, the IIP trace, zones, impacts. */
  function trackLayers() {
    var layers = { track: [], iip: [], zone: [], impact: [] };
    var features = (data.ground_track && data.ground_track.features) || [];
    features.forEach(function (f) {
      var g = f.geometry;
      if (!g) return;
      if (g.type === "LineString") layers.track.push(f);
      else if (g.type === "MultiLineString") layers.iip.push(f);
      else if (g.type === "Point") layers.impact.push(f);
      else if (g.type === "Polygon") layers.zone.push(asRings(f));
    });
    return layers;
  }

  /* A Polygon feature as its rings, filled in the plane of the map: a spherical polygon's fill
     depends on its winding, and RFC 7946's is the opposite of d3-geo's. */
  function asRings(f) {
    return { type: "Feature", properties: f.properties,
             geometry: { type: "MultiLineString", coordinates: f.geometry.coordinates } };
  }

  function drawMap(title, projection, layers, width, height) {
    var ns = "http://www.w3.org/2000/svg";
    var svg = document.createElementNS(ns, "svg");
    svg.setAttribute("class", "map");
    svg.setAttribute("width", width);
    svg.setAttribute("height", height);
    svg.setAttribute("viewBox", "0 0 " + width + " " + height);
    svg.setAttribute("aria-label", title);
    var path = d3.geoPath(projection);
    function add(d, cls) {
      var p = document.createElementNS(ns, "path");
      var text = path(d);
      if (!text) return;
      p.setAttribute("d", text);
      p.setAttribute("class", cls);
      svg.appendChild(p);
    }
    add({ type: "Sphere" }, "sea");
    add(d3.geoGraticule10(), "graticule");
    add(topojson.feature(land, land.objects.land), "land");
    ["zone", "ellipse", "track", "iip"].forEach(function (k) { (layers[k] || []).forEach(function (f) { add(f, k); }); });
    path.pointRadius(1.5);
    (layers.scatter || []).forEach(function (f) { add(f, "scatter"); });
    path.pointRadius(4);
    layers.impact.forEach(function (f) {
      add(f, "impact");
      var xy = projection(f.geometry.coordinates);
      if (!xy) return;
      var label = document.createElementNS(ns, "text");
      label.setAttribute("x", xy[0] + 6);
      label.setAttribute("y", xy[1] - 4);
      label.textContent = (f.properties && f.properties.name) || "impact";
      svg.appendChild(label);
    });
    root.appendChild(svg);
  }

  /* The world map and the map of the region of `regional` (features) with `layers` drawn, under
     `title` and a legend of [colour, text] items. */
  function maps(title, layers, legendItems, regional) {
    heading(title);
    var legend = el("p", null, "legend");
    legendItems.forEach(function (l) {
      var s = el("span"), i = el("i");
      i.style.background = l[0];
      s.appendChild(i); s.appendChild(document.createTextNode(l[1]));
      legend.appendChild(s);
    });
    root.appendChild(legend);
    var width = Math.max(480, Math.min(1200, root.clientWidth - 48)), height = Math.round(width / 2);
    drawMap("world map", d3.geoEquirectangular().fitSize([width, height], { type: "Sphere" }), layers, width, height);
    if (regional.length) {
      var region = d3.geoEquirectangular().fitExtent([[24, 24], [width - 24, height - 24]],
        { type: "FeatureCollection", features: regional });
      drawMap("regional map", region, layers, width, height);
    }
  }

  function runMaps() {
    var layers = trackLayers();
    /* The region of the flight: the track and the impacts (an IIP trace may circle the earth). */
    maps("Ground track, IIP trace and impacts", layers,
         [["#0b5cad", "ground track"], ["#d1242f", "vacuum IIP trace, impacts"], ["#8250df", "zones"]],
         layers.track.concat(layers.impact));
  }

  function impactsTable() {
    var imp = data.impacts;
    if (!imp || !imp.order.length || !imp.columns[imp.order[0]].length) return;
    heading("Impacts of the jettisoned parts");
    var shown = imp.order.filter(function (c) { return /part|phase|separation|impact_time|latitude|longitude|range|speed/.test(c); });
    table(shown.map(function (c) { return c.replace(/_/g, " ") + (imp.units[c] ? " [" + imp.units[c] + "]" : ""); }),
      imp.columns[shown[0]].map(function (_, r) {
        return shown.map(function (c) { var v = imp.columns[c][r]; return typeof v === "number" ? num(v, 3) : v; });
      }));
  }

  function optimisationSection() {
    if (!optimisation && !data.history) return;
    heading("Optimisation");
    if (optimisation) {
      root.appendChild(el("p", (optimisation.converged ? "converged" : "NOT converged") + ": " + optimisation.message +
        " (" + optimisation.runs + " runs, " + num(optimisation.wall_time_s, 2) + " s)", "subtitle"));
      table(["design variable", "initial", "optimum", "lower", "upper", "unit"],
        optimisation.design_variables.map(function (v) {
          return [v.name, num(v.initial, 6), num(v.optimum, 6), num(v.lower, 6), num(v.upper, 6), v.unit];
        }));
      if (optimisation.constraints && optimisation.constraints.length) {
        table(["constraint", "value", "unit", "met"], optimisation.constraints.map(function (c) {
          return [c.name, num(c.value !== undefined ? c.value : c.extreme, 6), c.unit, c.met ? "yes" : "NO"];
        }));
      }
    }
    var h = data.history;
    if (!h || !h.columns.iteration || !h.columns.iteration.length) return;
    var grid = el("div", null, "plots");
    root.appendChild(grid);
    var it = h.columns.iteration, objective = h.order.filter(function (c) { return /^objective/.test(c); })[0];
    if (objective) plot(grid, { title: "Objective", unit: h.units[objective] || "", series: [[objective, 1, "objective"]] }, h.columns, it, "iteration", null);
    plot(grid, { title: "Largest violation / tolerance", unit: "1", series: [["violation_over_tolerance", 1, "violation / tolerance"]] }, h.columns, it, "iteration", null);
  }

  /* ---- A Monte Carlo campaign (docs/montecarlo.md): its statistics, the histograms of its
     outputs (from every sample), the scatter of each ellipse pair with its covariance ellipses
     and the parts' impacts on the map (from the samples shown: at most a stated number). */
  var mc = data.montecarlo || null;
  var statusColours = { ok: "#0b5cad", other: "#d1242f" };

  /* `v` with `digits` significant digits, "-" when it is not a number. */
  function sig(v, digits) {
    return typeof v === "number" && isFinite(v) ? String(Number(v.toPrecision(digits || 6))) : "-";
  }
  function withUnit(name, unit) { return unit ? name + " [" + unit + "]" : name; }
  function fileName(p) { return typeof p === "string" ? p.split("/").pop() : ""; }

  function campaignHeader() {
    var s = mc.summary || {};
    root.appendChild(el("h1", "Monte Carlo campaign " + (fileName(s.campaign) || data.folder)));
    var parts = [mc.statistics.samples + " samples"];
    if (s.mission) parts.push("mission " + s.mission);
    if (mc.samples && mc.samples.stride > 1) {
      parts.push("the scatter plots and maps show " + mc.samples.shown + " of them (one in " + mc.samples.stride +
                 ", and every sample not ok)");
    }
    root.appendChild(el("p", parts.join(" \u00b7 "), "subtitle"));
  }

  function campaignTable() {
    var s = mc.summary || {}, st = mc.statistics, counts = st.status || {};
    heading("Campaign");
    var rows = [["samples", String(st.samples)]];
    ["ok", "limit_violated", "incomplete", "failed"].forEach(function (k) {
      rows.push([k.replace("_", " "), String(counts[k] || 0)]);
    });
    rows.push(["seed", mc.seed || "-"], ["nominal flight", st.nominal_status || "-"],
              ["wall time [s]", num(s.wall_time_s, 2)], ["samples per second", num(s.samples_per_s, 1)]);
    if (typeof s.flown === "number") rows.push(["flown, resumed", s.flown + ", " + (s.resumed || 0)]);
    if (s.processes && s.processes.length) {
      rows.push(["ranks x threads", s.processes.length + " x " + s.processes.map(function (p) { return p.threads; }).join(", ")]);
    }
    table(["", "value"], rows);
  }

  function statisticsTable(title, entries, nominal) {
    if (!entries || !entries.length) return;
    heading(title);
    table(["name", "unit", "nominal", "mean", "sd", "min", "0.135 %", "50 %", "99.865 %", "max", "count"],
      entries.map(function (e) {
        var st = e.statistics || {}, p = st.percentiles || {};
        return [e.name, e.unit || "", nominal ? sig(e.nominal) : "-", sig(st.mean), sig(st.sd, 4), sig(st.min),
                sig(p["0.135"]), sig(p["50"]), sig(p["99.865"]), sig(st.max), num(st.count, 0)];
      }));
  }

  function limitsTable() {
    var limits = mc.statistics.limits || [];
    if (!limits.length) return;
    heading("Limits");
    table(["output", "limit", "outside", "samples", "fraction [%]", "95 % interval [%]"], limits.map(function (l) {
      var bound = l.at_most !== undefined ? "at most " + sig(l.at_most) : "at least " + sig(l.at_least);
      var ci = l.interval || [];
      return [l.output, bound + " " + (l.unit || ""), String(l.outside), String(l.samples), num(100 * l.fraction, 3),
              num(100 * ci[0], 3) + " \u2013 " + num(100 * ci[1], 3)];
    }));
  }

  function ellipsesTable(title, ellipses, nameOf) {
    if (!ellipses.length) return;
    heading(title);
    var rows = [];
    ellipses.forEach(function (e) {
      (e.levels || []).forEach(function (l) {
        rows.push([nameOf(e), l.sigma + " sigma", num(100 * l.probability, 2), sig(l.semi_major), sig(l.semi_minor),
                   num(Math.abs(e.orientation_deg) < 5e-4 ? 0 : e.orientation_deg, 3), num(100 * l.inside_fraction, 2), String(e.count)]);
      });
    });
    table(["ellipse", "level", "holds [%]", "semi-major", "semi-minor", "orientation [deg]", "samples inside [%]", "pairs"], rows);
  }

  /* The limit lines of output `name`: [{x, label, colour}]. */
  function limitLines(name) {
    return (mc.statistics.limits || []).filter(function (l) { return l.output === name; }).map(function (l) {
      var atMost = l.at_most !== undefined;
      return { x: atMost ? l.at_most : l.at_least, label: atMost ? "at most" : "at least", colour: "#d1242f" };
    });
  }

  function histogram(container, output, hist) {
    var n = hist.counts.length, st = output.statistics || {}, p = st.percentiles || {};
    var x = hist.counts.map(function (_, i) { return hist.lower + (i + 0.5) * hist.width; });
    var lines = [{ x: st.mean, label: "mean", colour: "#1a7f37" }, { x: p["0.135"], label: "0.135 %" },
                 { x: p["99.865"], label: "99.865 %" }].concat(limitLines(output.name))
      .filter(function (l) { return typeof l.x === "number" && isFinite(l.x); });
    var xs = lines.map(function (l) { return l.x; }).concat([hist.lower, hist.lower + n * hist.width]);
    var lo = Math.min.apply(null, xs), hi = Math.max.apply(null, xs), pad = 0.04 * (hi - lo) || hist.width;
    var div = el("div", null, "plot");
    container.appendChild(div);
    new uPlot({
      title: withUnit(output.name, output.unit), width: plotWidth(), height: 240,
      scales: { x: { time: false, range: [lo - pad, hi + pad] },
                y: { range: [0, 1.1 * Math.max.apply(null, hist.counts)] } },
      series: [{ label: withUnit(output.name, output.unit) },
               { label: "samples", stroke: colours[0], fill: "rgba(11, 92, 173, 0.35)",
                 paths: uPlot.paths.bars({ size: [1, Infinity], align: 0 }), points: { show: false } }],
      axes: [{ label: withUnit(output.name, output.unit), space: 80 }, { label: "samples" }],
      plugins: [markerLines(lines)]
    }, [x, hist.counts], div);
  }

  function histograms() {
    var hs = mc.histograms || {};
    var shown = mc.statistics.outputs.filter(function (o) { return hs[o.name] && hs[o.name].counts.length; });
    if (!shown.length) return;
    heading("Outputs: histograms of every sample");
    root.appendChild(el("p", "The mean (green), the 0.135 and 99.865 percentiles (grey) and the limits (red).", "subtitle"));
    var grid = el("div", null, "plots");
    root.appendChild(grid);
    shown.forEach(function (o) { histogram(grid, o, hs[o.name]); });
  }

  /* Points of the outline of an ellipse's `level`, counter-clockwise and closed: mean +
     R(theta) (a cos t, b sin t), as src/montecarlo/ellipse.hpp defines it. */
  function ellipseOutline(e, level, points) {
    var th = e.orientation_deg * Math.PI / 180, c = Math.cos(th), s = Math.sin(th), out = [];
    for (var i = 0; i <= points; ++i) {
      var t = 2 * Math.PI * i / points, a = level.semi_major * Math.cos(t), b = level.semi_minor * Math.sin(t);
      out.push([e.mean[0] + c * a - s * b, e.mean[1] + s * a + c * b]);
    }
    return out;
  }

  /* A uPlot plugin drawing closed outlines ({points, colour}) in the plot's values. */
  function outlines(rings) {
    return { hooks: { draw: [function (u) {
      var ctx = u.ctx;
      ctx.save();
      ctx.beginPath(); ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height); ctx.clip();
      ctx.lineWidth = 1.5 * devicePixelRatio;
      rings.forEach(function (r) {
        ctx.strokeStyle = r.colour;
        ctx.beginPath();
        r.points.forEach(function (p, i) {
          var x = u.valToPos(p[0], "x", true), y = u.valToPos(p[1], "y", true);
          if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y);
        });
        ctx.stroke();
      });
      ctx.restore();
    }] } };
  }

  /* The shown samples with both values finite, in increasing x (uPlot's order): [x, y ok, y not ok]. */
  function scatterData(xs, ys, status) {
    var idx = xs.map(function (_, i) { return i; }).filter(function (i) {
      return typeof xs[i] === "number" && typeof ys[i] === "number";
    }).sort(function (a, b) { return xs[a] - xs[b]; });
    return [idx.map(function (i) { return xs[i]; }),
            idx.map(function (i) { return status[i] === "ok" ? ys[i] : null; }),
            idx.map(function (i) { return status[i] === "ok" ? null : ys[i]; })];
  }

  /* The range of values `vs` with 5 % of it added on each side. */
  function paddedRange(vs) {
    var lo = Math.min.apply(null, vs), hi = Math.max.apply(null, vs), pad = 0.05 * (hi - lo) || Math.abs(lo) * 1e-3 || 1;
    return [lo - pad, hi + pad];
  }

  function scatter(container, e, units) {
    var cols = mc.samples.columns;
    if (!cols[e.x] || !cols[e.y]) return;
    var d = scatterData(cols[e.x], cols[e.y], mc.samples.status);
    var rings = (e.count ? e.levels : []).map(function (l, i) {
      return { points: ellipseOutline(e, l, 72), colour: ["#1a7f37", "#bf8700", "#8250df"][i % 3] };
    });
    var ringX = [], ringY = [];
    rings.forEach(function (r) { r.points.forEach(function (p) { ringX.push(p[0]); ringY.push(p[1]); }); });
    var notNull = function (v) { return v !== null; };
    var xAll = d[0].concat(ringX), yAll = d[1].filter(notNull).concat(d[2].filter(notNull), ringY);
    if (!xAll.length) return;
    var point = function (colour) { return { show: true, size: 4, width: 1, stroke: colour, fill: colour }; };
    var div = el("div", null, "plot");
    container.appendChild(div);
    new uPlot({
      title: e.name + ": " + e.y + " against " + e.x, width: plotWidth(), height: 320,
      scales: { x: { time: false, range: paddedRange(xAll) }, y: { range: paddedRange(yAll) } },
      series: [{ label: withUnit(e.x, units[e.x]) },
               { label: "ok", stroke: statusColours.ok, paths: function () { return null; }, points: point(statusColours.ok) },
               { label: "not ok", stroke: statusColours.other, paths: function () { return null; }, points: point(statusColours.other) }],
      axes: [{ label: withUnit(e.x, units[e.x]), space: 80 }, { label: withUnit(e.y, units[e.y]), size: 80 }],
      plugins: [outlines(rings)]
    }, d, div);
  }

  function scatters() {
    var pairs = mc.statistics.ellipses || [];
    if (!pairs.length || !mc.samples) return;
    heading("Ellipse pairs: samples and covariance ellipses");
    root.appendChild(el("p", "The 1-, 2- and 3-sigma ellipses (green, amber, violet) hold 68.27, 95.45 and 99.73 % " +
      "of a bivariate normal distribution with the samples' mean and covariance; samples not ok in red.", "subtitle"));
    var grid = el("div", null, "plots");
    root.appendChild(grid);
    pairs.forEach(function (e) { scatter(grid, e, mc.samples.units); });
  }

  /* The map's layers of a campaign: each part's impact ellipses, its samples' impacts and its
     mean impact point (labelled). */
  function campaignLayers() {
    var layers = { track: [], iip: [], zone: [], ellipse: [], scatter: [], impact: [] };
    ((mc.impact_ellipses && mc.impact_ellipses.features) || []).forEach(function (f) {
      if (f.geometry && f.geometry.type === "Polygon") layers.ellipse.push(asRings(f));
    });
    var cols = (mc.samples && mc.samples.columns) || {};
    (mc.statistics.impact_ellipses || []).forEach(function (ie) {
      var lat = cols["impact." + ie.part + ".latitude"], lon = cols["impact." + ie.part + ".longitude"];
      if (lat && lon) {
        var points = lat.map(function (v, i) { return [lon[i], v]; }).filter(function (p) {
          return typeof p[0] === "number" && typeof p[1] === "number";
        });
        if (points.length) layers.scatter.push({ type: "Feature", properties: { name: ie.part }, geometry: { type: "MultiPoint", coordinates: points } });
      }
      if (typeof ie.mean_latitude_deg === "number" && typeof ie.mean_longitude_deg === "number") {
        layers.impact.push({ type: "Feature", properties: { name: ie.part },
                             geometry: { type: "Point", coordinates: [ie.mean_longitude_deg, ie.mean_latitude_deg] } });
      }
    });
    return layers;
  }

  function campaignMaps() {
    var layers = campaignLayers();
    if (!layers.ellipse.length && !layers.scatter.length && !layers.impact.length) return;
    maps("Impacts of the jettisoned parts", layers,
         [["#bf8700", "1-, 2-, 3-sigma impact ellipses"], ["#0b5cad", "samples' impacts"], ["#d1242f", "mean impact point"]],
         layers.ellipse.concat(layers.scatter, layers.impact));
    ellipsesTable("Impact ellipses [m east, m north of the mean impact]", mc.statistics.impact_ellipses || [], function (e) {
      return e.part + " (" + num(e.mean_latitude_deg, 4) + ", " + num(e.mean_longitude_deg, 4) + ")";
    });
  }

  function montecarloSection() {
    campaignHeader();
    campaignTable();
    histograms();
    statisticsTable("Outputs", mc.statistics.outputs, true);
    limitsTable();
    scatters();
    ellipsesTable("Ellipse pairs", mc.statistics.ellipses || [], function (e) { return e.name + " (" + e.x + ", " + e.y + ")"; });
    campaignMaps();
    statisticsTable("Inputs (nominal + offset)", mc.statistics.inputs, true);
  }

  if (mc) {
    montecarloSection();
    return;
  }

  header();
  eventsTable();
  timePlots();
  if (data.ground_track) runMaps();
  impactsTable();
  orbitTable();
  vehicleTables();
  optimisationSection();
})();
