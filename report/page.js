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

  /* A uPlot plugin drawing a vertical line and label at each event time. */
  function eventMarkers(events) {
    return { hooks: { draw: [function (u) {
      var ctx = u.ctx, top = u.bbox.top, bottom = u.bbox.top + u.bbox.height;
      ctx.save();
      ctx.strokeStyle = "rgba(90, 90, 90, 0.55)";
      ctx.fillStyle = "#444";
      ctx.font = Math.round(10 * devicePixelRatio) + "px sans-serif";
      ctx.setLineDash([4, 4]);
      events.forEach(function (e) {
        var x = u.valToPos(e.t_s, "x", true);
        if (!(x >= u.bbox.left && x <= u.bbox.left + u.bbox.width)) return;
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, bottom); ctx.stroke();
        ctx.save(); ctx.translate(x + 3, top + 4); ctx.rotate(Math.PI / 2); ctx.fillText(e.event, 0, 0); ctx.restore();
      });
      ctx.restore();
    }] } };
  }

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
      title: spec.title, width: Math.max(360, Math.min(620, root.clientWidth - 24)), height: 260,
      scales: { x: { time: false } },
      series: [{ label: xLabel }].concat(series.map(function (s, i) {
        return { label: s[2], stroke: colours[i % colours.length], width: 1.5 };
      })),
      axes: [{ label: xLabel }, { label: spec.unit }],
      plugins: markers ? [eventMarkers(markers)] : []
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
      else if (g.type === "Polygon") {
        /* As rings, filled in the plane of the map: a spherical polygon's fill depends on its
           winding, and RFC 7946's is the opposite of d3-geo's. */
        layers.zone.push({ type: "Feature", properties: f.properties,
                           geometry: { type: "MultiLineString", coordinates: g.coordinates } });
      }
    });
    return layers;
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
    ["zone", "track", "iip"].forEach(function (k) { layers[k].forEach(function (f) { add(f, k); }); });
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

  function maps() {
    var layers = trackLayers();
    heading("Ground track, IIP trace and impacts");
    var legend = el("p", null, "legend");
    [["#0b5cad", "ground track"], ["#d1242f", "vacuum IIP trace, impacts"], ["#8250df", "zones"]].forEach(function (l) {
      var s = el("span"), i = el("i");
      i.style.background = l[0];
      s.appendChild(i); s.appendChild(document.createTextNode(l[1]));
      legend.appendChild(s);
    });
    root.appendChild(legend);
    var width = Math.max(480, Math.min(1200, root.clientWidth - 48)), height = Math.round(width / 2);
    drawMap("world map", d3.geoEquirectangular().fitSize([width, height], { type: "Sphere" }), layers, width, height);
    /* The region of the flight: the track and the impacts (an IIP trace may circle the earth). */
    var shown = layers.track.concat(layers.impact);
    if (shown.length) {
      var region = d3.geoEquirectangular().fitExtent([[24, 24], [width - 24, height - 24]],
        { type: "FeatureCollection", features: shown });
      drawMap("regional map", region, layers, width, height);
    }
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

  header();
  eventsTable();
  timePlots();
  if (data.ground_track) maps();
  impactsTable();
  orbitTable();
  vehicleTables();
  optimisationSection();
})();
