// imbbop view: the replay viewer (inlined into the page by `imbbop view`; see
// docs/viewer-format.md for the data). One classic script, ES2020, no network, no modules.
//
// Test API: window.imbbopViewer (stable; the project's Selenium tests drive the page with it)
//   ready                 bool: true once the first frame has been drawn
//   readyAt               ms from navigation start to that first picture (null before)
//   error                 string or null: the fatal/setup/drawing error shown in #message
//   warnings              [string]: data.errors entries ("path: message") and dropped replays
//   replayCount()         number of replays loaded
//   select(k)             show replay k (frame 0); returns k or -1 if out of range
//   seek(i)               go to frame i (clamped to 0..n-1); returns the frame index
//   seekTime(t)           go to the first frame whose time is t (or, if none, the first later
//                         one); returns the frame index or -1 (no such frame: nothing moves)
//   play() / pause()      start / stop playback
//   setSpeed(x)           playback speed factor (0.25 .. 16; 1 = 10 cycles per second)
//   next(kind)/prev(kind) kind: 'goal' | 'shot' | 'catch' | 'mode' | 'any'; go to the next /
//                         previous such event; returns the new frame index or -1 (none: stays);
//                         throws on another kind
//   events(kind)          frame indices of that kind of event in the current replay
//   state()               { replay, frame, n, time, mode (name), score: [l, r], teams,
//                           ball: {x, y, vx, vy},
//                           players: [{side, unum, x, y, body, goalie, present, kick, catch,
//                                      tackle}] (every column; present false when state is 0),
//                           annotation (the annotation object drawn, or null; null while
//                           the overlay is off),
//                           annotationFaded (bool), playing, speed, showKickable, showOverlay,
//                           view: {x, y, zoom},
//                           title, trial (the replay's trial object or null) }
//   toCanvas(x, y)        field metres -> {x, y} CSS pixels from canvas#pitch's top-left
//                         (under the current view: zoom and pan)
//   setView({x, y, zoom}) view centre (m) and zoom (1 = the whole pitch and margin, up to 10);
//                         returns the view as clamped. fit(full): full true -> whole pitch,
//                         else the replay's own fit (trials open fitted to their play)
//   setKickable(b) / setOverlay(b)   the checkboxes (also keys k / a)
//   trials()              the trial list's rows after filtering: [{replay, pairing,
//                           trial_index, outcome, cause, cycles, shot_margin, title}]
//   setFilter({pairing, outcome, cause})  '' / null / undefined: any; returns trials()
//   openTrial(row)        click row `row` of trials() (selects that replay)
//   stats()               { setupMs, draws, lastDrawMs, meanDrawMs } (performance checks)
//   redraw()              draw now (normally drawing happens on requestAnimationFrame)
// Page: #message shows errors and data.errors (visible when there are any); the score bar's
// #frame reads "frame i+1 / n" (1-based for people; the API's frame indices are 0-based).
// Drawing: every API call that changes what is shown draws synchronously before returning,
// so a test may read canvas pixels at once. Pitch pixels: the canvas backing store is
// devicePixelRatio times the CSS size.
(function () {
  'use strict';

  // ---------------------------------------------------------------- constants
  const HALF_L = 52.5, HALF_W = 34, MARGIN = 5;
  const VIEW_W = 2 * (HALF_L + MARGIN), VIEW_H = 2 * (HALF_W + MARGIN);
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
  const CYCLES_PER_SECOND = 10;
  const KINDS = ['goal', 'shot', 'catch', 'mode'];
  const ST_KICK = 0x2, ST_GOALIE = 0x8, ST_CATCH = 0x10, ST_TACKLE = 0x1000;
  const SHOT_SPEED = 2.0, SHOT_POST_SLACK = 3.0;
  const TRAIL = 10;
  const FADE_CYCLES = 3;
  const COLORS = {
    l: '#ffe000', r: '#3c8cff', lGoalie: '#7dff6a', rGoalie: '#ff8fe8',
    ball: '#ffffff', goal: '#ffffff', shot: '#ff9a3c', catch: '#4fe3d2', mode: '#8a96a3',
    margin: '#ff9a3c', steal: '#4fe3d2',
  };
  const t0 = performance.now();

  // ---------------------------------------------------------------- DOM
  const $ = (id) => document.getElementById(id);
  const el = {
    message: $('message'), canvas: $('pitch'), wrap: $('pitch-wrap'),
    replaySelect: $('replay-select'), replayTitle: $('replay-title'),
    teamL: $('team-l'), teamR: $('team-r'), score: $('score'), mode: $('mode'),
    time: $('time'), frame: $('frame'), trialInfo: $('trial-info'),
    slider: $('slider'), markers: $('markers'), play: $('btn-play'), speed: $('speed'),
    jumpKind: $('jump-kind'), kickable: $('chk-kickable'), overlay: $('chk-overlay'),
    trials: $('trials'), trialTable: $('trial-table'), trialCount: $('trial-count'),
    fPairing: $('filter-pairing'), fOutcome: $('filter-outcome'), fCause: $('filter-cause'),
    plotWrap: $('plot-wrap'), plot: $('plot'), help: $('help'),
  };
  const ctx = el.canvas.getContext('2d');
  let api = null;   // window.imbbopViewer, set below

  // ---------------------------------------------------------------- state
  const S = {
    data: null, replays: [], warnings: [], k: -1, R: null, frame: 0,
    playing: false, speed: 1, acc: 0, lastTs: null, raf: 0, dirty: false,
    showKickable: false, showOverlay: true, ready: false, error: null,
    scale: 1, dpr: 1, cssW: 0, cssH: 0, pitchCache: null, pitchKey: '',
    view: { x: 0, y: 0, zoom: 1 }, drag: null,
    plotCache: null, plotW: 0, plotH: 0, markersKey: '',
    filter: { pairing: '', outcome: '', cause: '' }, trialRows: [], shownRows: [],
    draws: 0, drawMsSum: 0, lastDrawMs: 0, setupMs: 0, text: {},
  };

  // ---------------------------------------------------------------- messages
  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
  }
  function showMessages() {
    const parts = [];
    if (S.error) parts.push('<h3>The viewer cannot show this page</h3><div>' + escapeHtml(S.error) + '</div>');
    if (S.warnings.length) {
      parts.push('<h3>' + (S.error ? 'Also: ' : '') + S.warnings.length +
        (S.warnings.length === 1 ? ' input could not be read' : ' inputs could not be read') + '</h3><ul>' +
        S.warnings.map((w) => '<li><code>' + escapeHtml(w) + '</code></li>').join('') + '</ul>');
    }
    if (!S.error && parts.length) parts.unshift('<button class="dismiss" title="hide this message">hide</button>');
    el.message.innerHTML = parts.join('');
    const hide = el.message.querySelector('.dismiss');
    if (hide) hide.addEventListener('click', () => { el.message.hidden = true; S.cssW = 0; invalidate(); });
    el.message.className = S.error ? (S.ready ? 'error' : 'error fatal') : 'warn';
    el.message.hidden = parts.length === 0;
    S.cssW = 0;   // the pitch area may have changed size
  }
  function fail(reason) {
    if (!S.error) S.error = String(reason);
    else if (S.error.indexOf(String(reason)) < 0) S.error += '\n' + reason;
    S.playing = false;
    if (!S.ready) document.body.classList.add('fatal');   // nothing drawn: show only the reason
    try { updatePlayButton(); } catch (e) { /* ignore */ }
    showMessages();
    if (api) api.error = S.error;
  }
  window.addEventListener('error', (ev) => {
    const where = ev.filename ? ' (' + (ev.lineno || '?') + ':' + (ev.colno || '?') + ')' : '';
    fail('script error: ' + (ev.message || (ev.error && ev.error.message) || 'unknown') + where);
  });
  window.addEventListener('unhandledrejection', (ev) => {
    fail('script error: ' + (ev.reason && ev.reason.message ? ev.reason.message : String(ev.reason)));
  });

  // ---------------------------------------------------------------- data
  function isArr(a) { return Array.isArray(a); }
  function num(v, d) { return typeof v === 'number' && isFinite(v) ? v : d; }
  function fmt(v, digits) {
    if (v === null || v === undefined || typeof v !== 'number' || !isFinite(v)) return '—';
    return Number.isInteger(v) && digits === undefined ? String(v) : v.toFixed(digits === undefined ? 2 : digits);
  }

  // Checks one replay's shape; throws with the reason.
  function checkReplay(r) {
    if (!r || typeof r !== 'object') throw new Error('not an object');
    const n = r.n;
    if (!Number.isInteger(n) || n < 1) throw new Error('n must be a positive integer (got ' + JSON.stringify(n) + ')');
    if (!isArr(r.players)) throw new Error('players is not a list');
    const P = r.players.length;
    const want = { time: n, mode: n, score: 2 * n, ball: 4 * n, state: n * P, pos: 2 * n * P, body: n * P };
    for (const key of Object.keys(want)) {
      if (!isArr(r[key])) throw new Error(key + ' is not a list');
      if (r[key].length !== want[key]) throw new Error(key + ' has ' + r[key].length + ' values, expected ' + want[key]);
    }
    if (!isArr(r.modes)) throw new Error('modes is not a list');
    for (const p of r.players) {
      if (!p || (p.side !== 'l' && p.side !== 'r')) throw new Error('a player column has no side "l"/"r"');
    }
  }

  // Converts the columns to typed arrays once, and derives the events and annotation index.
  function prepare(r) {
    if (r._prep) return r._prep;
    const n = r.n, P = r.players.length;
    const f = r.field || {};
    const p = {
      n, P,
      time: Int32Array.from(r.time), mode: Int32Array.from(r.mode), score: Int32Array.from(r.score),
      ball: Float32Array.from(r.ball), state: Int32Array.from(r.state), pos: Float32Array.from(r.pos),
      body: Float32Array.from(r.body),
      players: r.players.map((c) => ({ side: c.side, unum: c.unum | 0 })),
      field: {
        goal_width: num(f.goal_width, 14.02), ball_size: num(f.ball_size, 0.085),
        player_size: num(f.player_size, 0.3), kickable_margin: num(f.kickable_margin, 0.7),
        catchable_area_l: num(f.catchable_area_l, 1.2), catchable_area_w: num(f.catchable_area_w, 1.0),
      },
      modes: r.modes.map(String),
      teams: isArr(r.teams) ? [String(r.teams[0] || ''), String(r.teams[1] || '')] : ['', ''],
      ann: null, annAt: null, annFaded: null, annFrames: null, firstShoot: -1, thresholds: {},
      events: {},
    };
    // first frame of each time
    const firstFrame = new Map();
    for (let i = 0; i < n; i++) if (!firstFrame.has(p.time[i])) firstFrame.set(p.time[i], i);
    p.firstFrame = firstFrame;
    // annotations
    const A = r.annotations;
    if (A && isArr(A.cycles) && A.cycles.length) {
      p.ann = A.cycles;
      p.thresholds = A.thresholds && typeof A.thresholds === 'object' ? A.thresholds : {};
      p.striker = A.striker || '';
      p.goalie = A.goalie || '';
      const byTime = new Map();
      A.cycles.forEach((c, j) => { if (c && typeof c.time === 'number') byTime.set(c.time, j); });
      p.annAt = new Int32Array(n).fill(-1);
      p.annFaded = new Uint8Array(n);
      for (let i = 0; i < n; i++) {
        const t = p.time[i];
        if (byTime.has(t)) { p.annAt[i] = byTime.get(t); continue; }
        for (let d = 1; d <= FADE_CYCLES; d++) {
          if (byTime.has(t - d)) { p.annAt[i] = byTime.get(t - d); p.annFaded[i] = 1; break; }
        }
      }
      p.annFrames = A.cycles.map((c) => (c && firstFrame.has(c.time) ? firstFrame.get(c.time) : -1));
      for (let j = 0; j < A.cycles.length; j++) {
        if (A.cycles[j] && A.cycles[j].decision === 'shoot' && p.annFrames[j] >= 0) { p.firstShoot = p.annFrames[j]; break; }
      }
    }
    p.events = deriveEvents(p);
    r._prep = p;
    return p;
  }

  function deriveEvents(p) {
    const { n, P, score, mode, state, ball } = p;
    const goal = [], modeEv = [], catchEv = [], shot = [];
    for (let i = 1; i < n; i++) {
      if (score[2 * i] !== score[2 * i - 2] || score[2 * i + 1] !== score[2 * i - 1]) goal.push(i);
      if (mode[i] !== mode[i - 1]) modeEv.push(i);
    }
    for (let i = 0; i < n; i++) {
      const base = i * P, prev = (i - 1) * P;
      for (let c = 0; c < P; c++) {
        const s = state[base + c];
        if ((s & ST_CATCH) && (i === 0 || !(state[prev + c] & ST_CATCH))) { catchEv.push(i); break; }
      }
    }
    if (p.ann) {
      for (let j = 0; j < p.ann.length; j++) {
        const c = p.ann[j];
        if (c && c.decision === 'shoot' && p.annFrames[j] >= 0) shot.push(p.annFrames[j]);
      }
    } else {
      const half = p.field.goal_width / 2 + SHOT_POST_SLACK;
      let last = -100;
      for (let i = 0; i < n; i++) {
        const base = i * P;
        let kicked = false;
        for (let c = 0; c < P; c++) {
          const s = state[base + c];
          if ((s & ST_KICK) && (i === 0 || !(state[(i - 1) * P + c] & ST_KICK))) { kicked = true; break; }
        }
        if (!kicked || i - last <= 2) continue;
        for (let j = i; j <= Math.min(i + 1, n - 1); j++) {
          const x = ball[4 * j], y = ball[4 * j + 1], vx = ball[4 * j + 2], vy = ball[4 * j + 3];
          if (Math.hypot(vx, vy) < SHOT_SPEED || Math.abs(vx) < 1e-6) continue;
          const gx = vx > 0 ? HALF_L : -HALF_L;
          const yc = y + vy * (gx - x) / vx;
          if (Math.abs(yc) <= half) { shot.push(i); last = i; break; }
        }
      }
    }
    const uniq = (a) => Array.from(new Set(a)).sort((x, y) => x - y);
    const ev = { goal: uniq(goal), shot: uniq(shot), catch: uniq(catchEv), mode: uniq(modeEv) };
    ev.any = uniq([].concat(ev.goal, ev.shot, ev.catch, ev.mode));
    return ev;
  }

  // ---------------------------------------------------------------- geometry
  function layout() {
    const dpr = window.devicePixelRatio || 1;
    const W = Math.max(50, el.wrap.clientWidth - 8), H = Math.max(40, el.wrap.clientHeight - 8);
    let s = Math.min(W / VIEW_W, H / VIEW_H);
    const cssW = Math.max(1, Math.floor(VIEW_W * s)), cssH = Math.max(1, Math.floor(VIEW_H * s));
    s = Math.min(cssW / VIEW_W, cssH / VIEW_H);
    if (cssW !== S.cssW || cssH !== S.cssH || dpr !== S.dpr) {
      S.scale = s; S.dpr = dpr; S.cssW = cssW; S.cssH = cssH;
      el.canvas.style.width = cssW + 'px';
      el.canvas.style.height = cssH + 'px';
      el.canvas.width = Math.round(cssW * dpr);
      el.canvas.height = Math.round(cssH * dpr);
      S.plotCache = null;
      S.markersKey = '';
      S.pitchKey = '';
    }
    const key = cssW + 'x' + cssH + '*' + dpr + ':' + S.view.x + ',' + S.view.y + ',' + S.view.zoom;
    if (key !== S.pitchKey || !S.pitchCache) { S.pitchKey = key; S.pitchCache = drawPitchCache(); }
  }
  // field metres -> CSS pixels of the pitch canvas (the view: centre S.view.x/y, zoom factor)
  function cssX(x) { return ((x - S.view.x) * S.view.zoom + VIEW_W / 2) * S.scale; }
  function cssY(y) { return ((y - S.view.y) * S.view.zoom + VIEW_H / 2) * S.scale; }
  // field metres -> device pixels of the pitch canvas
  function dx(x) { return cssX(x) * S.dpr; }
  function dy(y) { return cssY(y) * S.dpr; }
  function dm(m) { return m * S.view.zoom * S.scale * S.dpr; }
  // CSS pixels -> field metres
  function fieldX(px) { return (px / S.scale - VIEW_W / 2) / S.view.zoom + S.view.x; }
  function fieldY(py) { return (py / S.scale - VIEW_H / 2) / S.view.zoom + S.view.y; }
  function setView(x, y, zoom) {
    const z = Math.max(1, Math.min(10, Number(zoom) || 1));
    const mx = (VIEW_W / 2) * (1 - 1 / z), my = (VIEW_H / 2) * (1 - 1 / z);
    const v = { x: Math.max(-mx, Math.min(mx, Number(x) || 0)), y: Math.max(-my, Math.min(my, Number(y) || 0)), zoom: z };
    v.x = Math.round(v.x * 1000) / 1000; v.y = Math.round(v.y * 1000) / 1000; v.zoom = Math.round(v.zoom * 1000) / 1000;
    S.view = v;
    invalidate();
    return Object.assign({}, v);
  }
  // the view that shows everything that moves in the replay (trials: the attacking end)
  function fitView(R) {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const add = (x, y) => { if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y; };
    for (let i = 0; i < R.n; i++) {
      add(R.ball[4 * i], R.ball[4 * i + 1]);
      for (let c = 0; c < R.P; c++) if (R.state[i * R.P + c]) add(R.pos[2 * (i * R.P + c)], R.pos[2 * (i * R.P + c) + 1]);
    }
    if (!isFinite(x0)) return { x: 0, y: 0, zoom: 1 };
    // keep a goal in view when the play is near one
    const half = R.field.goal_width / 2 + 2;
    if (x1 > 30) { x1 = Math.max(x1, HALF_L + 3); y0 = Math.min(y0, -half); y1 = Math.max(y1, half); }
    if (x0 < -30) { x0 = Math.min(x0, -HALF_L - 3); y0 = Math.min(y0, -half); y1 = Math.max(y1, half); }
    x0 -= 5; x1 += 5; y0 -= 5; y1 += 5;
    const zoom = Math.min(VIEW_W / (x1 - x0), VIEW_H / (y1 - y0));
    return { x: (x0 + x1) / 2, y: (y0 + y1) / 2, zoom: Math.max(1, Math.min(6, zoom)) };
  }

  function drawPitchCache() {
    const c = document.createElement('canvas');
    c.width = el.canvas.width; c.height = el.canvas.height;
    const g = c.getContext('2d');
    g.fillStyle = '#184a27';
    g.fillRect(0, 0, c.width, c.height);
    // mowing stripes inside the field
    const stripes = 14, sw = 2 * HALF_L / stripes;
    for (let i = 0; i < stripes; i++) {
      g.fillStyle = i % 2 ? '#1c5530' : '#1a502d';
      g.fillRect(dx(-HALF_L + i * sw), dy(-HALF_W), dm(sw) + 0.5, dm(2 * HALF_W));
    }
    g.strokeStyle = 'rgba(255,255,255,0.82)';
    g.fillStyle = 'rgba(255,255,255,0.82)';
    g.lineWidth = Math.max(1.5 * S.dpr, dm(0.12));
    const rect = (x0, y0, x1, y1) => { g.strokeRect(dx(x0), dy(y0), dx(x1) - dx(x0), dy(y1) - dy(y0)); };
    rect(-HALF_L, -HALF_W, HALF_L, HALF_W);
    g.beginPath(); g.moveTo(dx(0), dy(-HALF_W)); g.lineTo(dx(0), dy(HALF_W)); g.stroke();
    g.beginPath(); g.arc(dx(0), dy(0), dm(9.15), 0, 2 * Math.PI); g.stroke();
    const spot = (x, y) => { g.beginPath(); g.arc(dx(x), dy(y), Math.max(1.5, dm(0.25)), 0, 2 * Math.PI); g.fill(); };
    spot(0, 0);
    const arcA = Math.acos(5.5 / 9.15);
    for (const sgn of [-1, 1]) {
      const gl = sgn * HALF_L;
      rect(Math.min(gl, gl - sgn * 16.5), -20.16, Math.max(gl, gl - sgn * 16.5), 20.16);
      rect(Math.min(gl, gl - sgn * 5.5), -9.16, Math.max(gl, gl - sgn * 5.5), 9.16);
      spot(sgn * 41.5, 0);
      g.beginPath();
      if (sgn > 0) g.arc(dx(41.5), dy(0), dm(9.15), Math.PI - arcA, Math.PI + arcA);
      else g.arc(dx(-41.5), dy(0), dm(9.15), -arcA, arcA);
      g.stroke();
    }
    // corner arcs: circles clipped to the field
    g.save();
    g.beginPath(); g.rect(dx(-HALF_L), dy(-HALF_W), dm(2 * HALF_L), dm(2 * HALF_W)); g.clip();
    for (const cx of [-HALF_L, HALF_L]) for (const cy of [-HALF_W, HALF_W]) {
      g.beginPath(); g.arc(dx(cx), dy(cy), dm(1), 0, 2 * Math.PI); g.stroke();
    }
    g.restore();
    return c;
  }
  function drawGoals(g, R) {
    const half = R.field.goal_width / 2, depth = 2.44;
    g.lineWidth = Math.max(1.5, dm(0.18));
    for (const sgn of [-1, 1]) {
      const gl = sgn * HALF_L, back = sgn * (HALF_L + depth);
      g.fillStyle = 'rgba(10,14,18,0.55)';
      g.fillRect(Math.min(dx(gl), dx(back)), dy(-half), Math.abs(dx(back) - dx(gl)), dy(half) - dy(-half));
      g.strokeStyle = '#f4f4f4';
      g.beginPath();
      g.moveTo(dx(gl), dy(-half)); g.lineTo(dx(back), dy(-half)); g.lineTo(dx(back), dy(half)); g.lineTo(dx(gl), dy(half));
      g.stroke();
      g.fillStyle = '#ffffff';
      for (const sy of [-1, 1]) { g.beginPath(); g.arc(dx(gl), dy(sy * half), Math.max(2, dm(0.2)), 0, 2 * Math.PI); g.fill(); }
    }
  }

  // ---------------------------------------------------------------- drawing
  function playerRadius() { return Math.max(dm(0.65), 5.5 * S.dpr); }

  function render() {
    if (!S.R) return;
    const t = performance.now();
    try {
      layout();
      drawFrame();
      updateText();
      drawPlot();
      drawMarkers();
      S.dirty = false;
      S.draws++;
      S.lastDrawMs = performance.now() - t;
      S.drawMsSum += S.lastDrawMs;
      if (!S.ready) {
        S.ready = true;
        document.body.classList.remove('fatal');
        api.ready = true;
        S.setupMs = performance.now() - t0;
        api.readyAt = performance.now();  // ms since navigation start
        showMessages();
      }
    } catch (e) {
      fail('drawing failed: ' + (e && e.message ? e.message : e));
    }
  }

  function drawFrame() {
    const R = S.R, i = S.frame, P = R.P;
    const g = ctx;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.globalAlpha = 1;
    g.drawImage(S.pitchCache, 0, 0);
    drawGoals(g, R);
    const ann = currentAnnotation();
    if (ann && S.showOverlay) drawAnnotation(g, ann.a, ann.faded, 'under');
    const rad = playerRadius();
    const base = i * P;
    const kr = dm(R.field.player_size + R.field.kickable_margin);
    // areas first (under players)
    if (S.showKickable) {
      g.lineWidth = Math.max(1, S.dpr);
      for (let c = 0; c < P; c++) {
        const st = R.state[base + c];
        if (!st) continue;
        const x = dx(R.pos[2 * (base + c)]), y = dy(R.pos[2 * (base + c) + 1]);
        g.fillStyle = 'rgba(255,255,255,0.10)';
        g.strokeStyle = 'rgba(255,255,255,0.7)';
        g.beginPath(); g.arc(x, y, kr, 0, 2 * Math.PI); g.fill(); g.stroke();
        if (st & ST_GOALIE) {
          const a = R.body[base + c] * Math.PI / 180;
          g.save();
          g.translate(x, y); g.rotate(a);
          g.fillStyle = 'rgba(255,143,232,0.28)';
          g.strokeStyle = '#ffb3f0';
          g.lineWidth = Math.max(1.5, 1.5 * S.dpr);
          const L = dm(R.field.catchable_area_l), Wd = dm(R.field.catchable_area_w);
          g.fillRect(0, -Wd / 2, L, Wd);
          g.strokeRect(0, -Wd / 2, L, Wd);
          g.restore();
        }
      }
    }
    // ball trail
    const b = R.ball;
    g.lineCap = 'round';
    for (let j = Math.max(0, i - TRAIL); j < i; j++) {
      // no segment across a jump (the referee placing the ball): a ball moves < 3 m a cycle
      const ddx = b[4 * j + 4] - b[4 * j], ddy = b[4 * j + 5] - b[4 * j + 1];
      if (ddx * ddx + ddy * ddy > 16) continue;
      const a = (j - (i - TRAIL)) / TRAIL;
      g.strokeStyle = 'rgba(255,255,255,' + (0.08 + 0.5 * a).toFixed(3) + ')';
      g.lineWidth = Math.max(1, S.dpr * (1 + 1.5 * a));
      g.beginPath(); g.moveTo(dx(b[4 * j]), dy(b[4 * j + 1])); g.lineTo(dx(b[4 * j + 4]), dy(b[4 * j + 5])); g.stroke();
    }
    // players
    const inCone = ann && S.showOverlay && isArr(ann.a.in_cone) ? ann.a.in_cone : null;
    const fontPx = Math.round(Math.max(10, Math.min(15, rad * 0.9 / S.dpr + 4)) * S.dpr);
    g.font = '600 ' + fontPx + 'px system-ui, "DejaVu Sans", Arial, sans-serif';
    g.textBaseline = 'middle';
    g.textAlign = 'left';
    for (let c = 0; c < P; c++) {
      const st = R.state[base + c];
      if (!st) continue;
      const pl = R.players[c];
      const x = dx(R.pos[2 * (base + c)]), y = dy(R.pos[2 * (base + c) + 1]);
      const a = R.body[base + c] * Math.PI / 180;
      const goalie = (st & ST_GOALIE) !== 0;
      const left = pl.side === 'l';
      if (inCone && inCone.some((q) => q && q.side === pl.side && q.unum === pl.unum)) {
        g.strokeStyle = ann.faded ? 'rgba(255,80,80,0.45)' : '#ff4d4d';
        g.lineWidth = 2.5 * S.dpr;
        g.beginPath(); g.arc(x, y, rad + 4 * S.dpr, 0, 2 * Math.PI); g.stroke();
      }
      // body: a wedge tip outside the disc
      g.fillStyle = left ? (goalie ? COLORS.lGoalie : COLORS.l) : (goalie ? COLORS.rGoalie : COLORS.r);
      g.beginPath();
      g.moveTo(x + Math.cos(a) * (rad + 5 * S.dpr), y + Math.sin(a) * (rad + 5 * S.dpr));
      g.lineTo(x + Math.cos(a + 0.5) * rad * 0.95, y + Math.sin(a + 0.5) * rad * 0.95);
      g.lineTo(x + Math.cos(a - 0.5) * rad * 0.95, y + Math.sin(a - 0.5) * rad * 0.95);
      g.closePath();
      g.fill();
      g.beginPath(); g.arc(x, y, rad, 0, 2 * Math.PI); g.fill();
      g.lineWidth = (goalie ? 2.5 : 1.2) * S.dpr;
      g.strokeStyle = goalie ? '#ffffff' : 'rgba(0,0,0,0.75)';
      g.stroke();
      // body line from the disc's inner part to its edge (the centre pixel stays the team colour)
      g.strokeStyle = 'rgba(0,0,0,0.8)';
      g.lineWidth = Math.max(1.5, 1.8 * S.dpr);
      g.beginPath();
      g.moveTo(x + Math.cos(a) * rad * 0.45, y + Math.sin(a) * rad * 0.45);
      g.lineTo(x + Math.cos(a) * (rad + 4 * S.dpr), y + Math.sin(a) * (rad + 4 * S.dpr));
      g.stroke();
      // flags, subtle
      if (st & ST_KICK) {
        g.strokeStyle = 'rgba(255,255,255,0.85)'; g.lineWidth = 1.2 * S.dpr;
        g.beginPath(); g.arc(x, y, rad + 2.5 * S.dpr, a - 0.9, a + 0.9); g.stroke();
      }
      if (st & ST_CATCH) {
        g.strokeStyle = COLORS.catch; g.lineWidth = 2 * S.dpr;
        g.beginPath(); g.arc(x, y, rad + 3 * S.dpr, 0, 2 * Math.PI); g.stroke();
      }
      if (st & ST_TACKLE) {
        g.strokeStyle = 'rgba(255,90,90,0.9)'; g.lineWidth = 1.5 * S.dpr;
        g.setLineDash([2 * S.dpr, 2 * S.dpr]);
        g.beginPath(); g.arc(x, y, rad + 3 * S.dpr, 0, 2 * Math.PI); g.stroke();
        g.setLineDash([]);
      }
      // number, beside the disc (upper right) as rcssmonitor does
      const tx = x + rad * 0.75, ty = y - rad * 1.05;
      g.lineWidth = 3 * S.dpr; g.strokeStyle = 'rgba(0,0,0,0.75)';
      g.strokeText(String(pl.unum), tx, ty);
      g.fillStyle = '#ffffff';
      g.fillText(String(pl.unum), tx, ty);
    }
    // ball
    const bx = dx(b[4 * i]), by = dy(b[4 * i + 1]);
    const br = Math.max(dm(0.22), 3.5 * S.dpr);
    g.fillStyle = COLORS.ball;
    g.beginPath(); g.arc(bx, by, br, 0, 2 * Math.PI); g.fill();
    g.lineWidth = 1.2 * S.dpr; g.strokeStyle = '#000'; g.stroke();
    if (ann && S.showOverlay) drawAnnotation(g, ann.a, ann.faded, 'over');
  }

  function currentAnnotation() {
    const R = S.R;
    if (!R.ann) return null;
    const j = R.annAt[S.frame];
    if (j < 0 || !R.ann[j]) return null;
    return { a: R.ann[j], faded: R.annFaded[S.frame] === 1 };
  }
  function pt(v) { return isArr(v) && v.length >= 2 && typeof v[0] === 'number' && typeof v[1] === 'number'; }

  function drawAnnotation(g, a, faded, layer) {
    g.save();
    g.globalAlpha = faded ? 0.4 : 1;
    const u = S.dpr;
    if (layer === 'under') {
      const cone = a.cone;
      if (cone && pt(cone.vertex) && pt(cone.goal) && typeof cone.half_angle_deg === 'number') {
        const [vx, vy] = cone.vertex, [gx, gy] = cone.goal;
        const dir = Math.atan2(gy - vy, gx - vx), h = cone.half_angle_deg * Math.PI / 180;
        const ends = [dir - h, dir + h].map((ang) => {
          const cx = Math.cos(ang), cy = Math.sin(ang);
          let t = 60;
          if (Math.abs(cx) > 1e-9 && (gx - vx) * cx > 0) t = Math.min(t, (gx - vx) / cx);
          return [vx + cx * t, vy + cy * t];
        });
        g.fillStyle = 'rgba(255,255,255,0.10)';
        g.strokeStyle = 'rgba(255,255,255,0.55)';
        g.lineWidth = 1.2 * u;
        g.setLineDash([5 * u, 4 * u]);
        g.beginPath();
        g.moveTo(dx(vx), dy(vy)); g.lineTo(dx(ends[0][0]), dy(ends[0][1])); g.lineTo(dx(ends[1][0]), dy(ends[1][1])); g.closePath();
        g.fill(); g.stroke();
        g.setLineDash([]);
      }
      // ball path to the aim point
      const R = S.R, i = S.frame;
      if (pt(a.aim)) {
        g.strokeStyle = 'rgba(255,154,60,0.95)';
        g.lineWidth = 2 * u;
        g.setLineDash([7 * u, 4 * u]);
        g.beginPath(); g.moveTo(dx(R.ball[4 * i]), dy(R.ball[4 * i + 1])); g.lineTo(dx(a.aim[0]), dy(a.aim[1])); g.stroke();
        g.setLineDash([]);
      }
    } else {
      if (isArr(a.targets)) {
        a.targets.forEach((tg, j) => {
          if (!pt(tg)) return;
          const chosen = j === a.chosen;
          const x = dx(tg[0]), y = dy(tg[1]), r = (chosen ? 6 : 4.5) * u;
          g.strokeStyle = chosen ? '#ffdd55' : 'rgba(255,255,255,0.6)';
          g.lineWidth = (chosen ? 2.5 : 1.5) * u;
          g.beginPath(); g.moveTo(x - r, y - r); g.lineTo(x + r, y + r); g.moveTo(x - r, y + r); g.lineTo(x + r, y - r); g.stroke();
        });
      }
      if (pt(a.aim)) {
        g.strokeStyle = '#ff9a3c'; g.lineWidth = 2 * u;
        g.beginPath(); g.arc(dx(a.aim[0]), dy(a.aim[1]), 5 * u, 0, 2 * Math.PI); g.stroke();
        g.fillStyle = '#ff9a3c';
        g.beginPath(); g.arc(dx(a.aim[0]), dy(a.aim[1]), 1.8 * u, 0, 2 * Math.PI); g.fill();
      }
      if (pt(a.blocking_point)) {
        const x = dx(a.blocking_point[0]), y = dy(a.blocking_point[1]), r = 5 * u;
        g.fillStyle = '#ff4dd2'; g.strokeStyle = '#000'; g.lineWidth = 1 * u;
        g.beginPath(); g.moveTo(x, y - r); g.lineTo(x + r, y); g.lineTo(x, y + r); g.lineTo(x - r, y); g.closePath();
        g.fill(); g.stroke();
      }
      drawAnnotationBox(g, a, faded);
    }
    g.restore();
  }

  function drawAnnotationBox(g, a, faded) {
    const u = S.dpr;
    const lines = [
      ['decision', a.decision === 'shoot' ? 'SHOOT' : String(a.decision || '—')],
      ['T', fmt(a.T, 1)], ['t', fmt(a.t, 1)],
      ['shot_margin', fmt(a.shot_margin, 2)], ['cycles_to_steal', fmt(a.cycles_to_steal, 1)],
      ['goal_distance', fmt(a.goal_distance, 1) + ' m'],
      ['breakaway', a.breakaway === undefined ? '—' : (a.breakaway ? 'yes' : 'no')],
      ['cycle', String(a.time) + (faded ? ' (earlier)' : '')],
    ];
    const fs = Math.round(12 * u);
    g.font = fs + 'px system-ui, "DejaVu Sans", Arial, sans-serif';
    g.textBaseline = 'middle';
    const lh = Math.round(fs * 1.35), pad = 7 * u;
    const w = 190 * u, h = pad * 2 + lh * lines.length;
    // the corner that hides the fewest of: ball, players, aim, targets, blocking point
    const R = S.R, i = S.frame, CW = el.canvas.width, CH = el.canvas.height;
    const pts = [[R.ball[4 * i], R.ball[4 * i + 1]]];
    for (let c = 0; c < R.P; c++) if (R.state[i * R.P + c]) pts.push([R.pos[2 * (i * R.P + c)], R.pos[2 * (i * R.P + c) + 1]]);
    for (const q of [a.aim, a.blocking_point].concat(isArr(a.targets) ? a.targets : [])) if (pt(q)) pts.push(q);
    let x0 = 8 * u, y0 = 8 * u, best = Infinity;
    for (const [cx, cy] of [[8 * u, 8 * u], [8 * u, CH - h - 8 * u], [CW - w - 8 * u, 8 * u], [CW - w - 8 * u, CH - h - 8 * u]]) {
      let cost = 0;
      for (const q of pts) {
        const px = dx(q[0]), py = dy(q[1]), m = 14 * u;
        if (px > cx - m && px < cx + w + m && py > cy - m && py < cy + h + m) cost++;
      }
      if (cost < best) { best = cost; x0 = cx; y0 = cy; }
    }
    g.globalAlpha = faded ? 0.55 : 0.92;
    g.fillStyle = 'rgba(12,16,20,0.85)';
    g.fillRect(x0, y0, w, h);
    g.strokeStyle = a.decision === 'shoot' ? '#ff9a3c' : 'rgba(255,255,255,0.25)';
    g.lineWidth = 1 * u;
    g.strokeRect(x0 + 0.5, y0 + 0.5, w - 1, h - 1);
    lines.forEach(([k, v], j) => {
      const y = y0 + pad + lh * (j + 0.5);
      g.textAlign = 'left'; g.fillStyle = '#9aa4ad'; g.fillText(k, x0 + pad, y);
      g.textAlign = 'right';
      g.fillStyle = k === 'decision' && a.decision === 'shoot' ? '#ff9a3c' : '#e6e9ec';
      g.fillText(v, x0 + w - pad, y);
    });
    g.textAlign = 'left';
  }

  function setText(node, key, html) {
    if (S.text[key] !== html) { S.text[key] = html; node.innerHTML = html; }
  }
  function updateText() {
    const R = S.R, i = S.frame;
    const mode = R.modes[R.mode[i]] !== undefined ? R.modes[R.mode[i]] : 'mode ' + R.mode[i];
    setText(el.teamL, 'tl', escapeHtml(R.teams[0] || 'left'));
    setText(el.teamR, 'tr', escapeHtml(R.teams[1] || 'right'));
    setText(el.score, 'sc', R.score[2 * i] + ' : ' + R.score[2 * i + 1]);
    setText(el.mode, 'md', escapeHtml(mode));
    if (el.mode.className !== 'mode ' + mode) el.mode.className = 'mode ' + mode;
    setText(el.time, 'tm', 'cycle <b>' + R.time[i] + '</b>');
    setText(el.frame, 'fr', 'frame <b>' + (i + 1) + '</b> / ' + R.n);
    const v = String(i);
    if (el.slider.value !== v) el.slider.value = v;
  }

  // ---------------------------------------------------------------- timeline markers
  function drawMarkers() {
    const c = el.markers, dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth, h = c.clientHeight;
    const key = S.k + ':' + w + 'x' + h + '*' + dpr;
    if (key === S.markersKey) return;
    S.markersKey = key;
    c.width = Math.max(1, Math.round(w * dpr)); c.height = Math.max(1, Math.round(h * dpr));
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    const R = S.R, n = R.n;
    const X = (f) => 7 + (n > 1 ? f / (n - 1) : 0) * (w - 14);
    const draw = (list, color, y0, y1, lw) => {
      g.strokeStyle = color; g.lineWidth = lw;
      g.beginPath();
      for (const f of list) { const x = Math.round(X(f)) + 0.5; g.moveTo(x, y0); g.lineTo(x, y1); }
      g.stroke();
    };
    draw(R.events.mode, 'rgba(138,150,163,0.55)', 21, 28, 1);
    draw(R.events.catch, COLORS.catch, 1, 10, 2);
    draw(R.events.shot, COLORS.shot, 1, 10, 2);
    draw(R.events.goal, COLORS.goal, 0, 12, 3);
  }

  // ---------------------------------------------------------------- plot
  function drawPlot() {
    const R = S.R;
    if (!R.ann) return;
    const c = el.plot, dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth, h = c.clientHeight;
    if (w < 10 || h < 10) return;
    if (!S.plotCache || S.plotW !== w || S.plotH !== h || S.plotK !== S.k) {
      S.plotW = w; S.plotH = h; S.plotK = S.k;
      c.width = Math.round(w * dpr); c.height = Math.round(h * dpr);
      S.plotCache = buildPlot(R, w, h, dpr);
    }
    const g = c.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.drawImage(S.plotCache.canvas, 0, 0);
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    const x = S.plotCache.X(S.frame);
    g.strokeStyle = '#ffffff'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(x, S.plotCache.top); g.lineTo(x, S.plotCache.bottom); g.stroke();
  }
  function buildPlot(R, w, h, dpr) {
    const cv = document.createElement('canvas');
    cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr);
    const g = cv.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    const left = 44, right = 150, top = 8, bottom = h - 16;
    const n = R.n;
    const X = (f) => left + (n > 1 ? f / (n - 1) : 0) * (w - left - right);
    const ms = [], cs = [];
    R.ann.forEach((a, j) => {
      const f = R.annFrames[j];
      if (f < 0 || !a) return;
      if (typeof a.shot_margin === 'number' && isFinite(a.shot_margin)) ms.push([f, a.shot_margin]);
      if (typeof a.cycles_to_steal === 'number' && isFinite(a.cycles_to_steal)) cs.push([f, a.cycles_to_steal]);
    });
    const th = R.thresholds || {};
    let lo = 0, hi = 1;
    const vals = ms.map((p) => p[1]).concat(cs.map((p) => p[1]));
    if (typeof th.margin === 'number') vals.push(th.margin);
    if (typeof th.steal === 'number') vals.push(th.steal);
    for (const v of vals) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    lo = Math.max(lo, -40); hi = Math.min(hi, 60);
    const span = hi - lo || 1;
    lo -= span * 0.06; hi += span * 0.06;
    const Y = (v) => bottom - (Math.min(hi, Math.max(lo, v)) - lo) / (hi - lo) * (bottom - top);
    g.fillStyle = '#161b20';
    g.fillRect(left, top, w - left - right, bottom - top);
    g.font = '11px system-ui, "DejaVu Sans", Arial, sans-serif';
    g.fillStyle = '#9aa4ad'; g.textBaseline = 'middle'; g.textAlign = 'right';
    // ticks
    const step = niceStep((hi - lo) / 4);
    g.strokeStyle = 'rgba(255,255,255,0.07)'; g.lineWidth = 1;
    for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) {
      const y = Math.round(Y(v)) + 0.5;
      g.beginPath(); g.moveTo(left, y); g.lineTo(w - right, y); g.stroke();
      g.fillText(String(Math.round(v * 100) / 100), left - 5, y);
    }
    if (lo < 0 && hi > 0) {
      g.strokeStyle = 'rgba(255,255,255,0.25)';
      g.beginPath(); g.moveTo(left, Math.round(Y(0)) + 0.5); g.lineTo(w - right, Math.round(Y(0)) + 0.5); g.stroke();
    }
    // thresholds
    g.setLineDash([5, 4]); g.lineWidth = 1.2;
    if (typeof th.margin === 'number') { g.strokeStyle = COLORS.margin; g.beginPath(); g.moveTo(left, Y(th.margin)); g.lineTo(w - right, Y(th.margin)); g.stroke(); }
    if (typeof th.steal === 'number') { g.strokeStyle = COLORS.steal; g.beginPath(); g.moveTo(left, Y(th.steal)); g.lineTo(w - right, Y(th.steal)); g.stroke(); }
    g.setLineDash([]);
    // series (a gap wherever cycles are missing)
    const series = (pts, color) => {
      g.strokeStyle = color; g.fillStyle = color; g.lineWidth = 1.8;
      g.beginPath();
      let prev = null;
      for (const [f, v] of pts) {
        if (prev !== null && R.time[f] - R.time[prev] <= 1) g.lineTo(X(f), Y(v)); else g.moveTo(X(f), Y(v));
        prev = f;
      }
      g.stroke();
      if (pts.length < 60) for (const [f, v] of pts) { g.beginPath(); g.arc(X(f), Y(v), 1.8, 0, 2 * Math.PI); g.fill(); }
    };
    series(ms, COLORS.margin);
    series(cs, COLORS.steal);
    // decision moment
    if (R.firstShoot >= 0) {
      const x = X(R.firstShoot);
      g.strokeStyle = '#ffdd55'; g.lineWidth = 2;
      g.beginPath(); g.moveTo(x, top); g.lineTo(x, bottom); g.stroke();
      g.fillStyle = '#ffdd55'; g.textAlign = 'center'; g.textBaseline = 'top';
      g.fillText('shoot', x, bottom + 2);
    }
    // legend
    g.textAlign = 'left'; g.textBaseline = 'middle';
    const lx = w - right + 12;
    const item = (y, color, dash, label) => {
      g.strokeStyle = color; g.lineWidth = 1.8; g.setLineDash(dash);
      g.beginPath(); g.moveTo(lx, y); g.lineTo(lx + 18, y); g.stroke(); g.setLineDash([]);
      g.fillStyle = '#c9d1d8'; g.fillText(label, lx + 24, y);
    };
    item(top + 8, COLORS.margin, [], 'shot_margin');
    item(top + 24, COLORS.steal, [], 'cycles_to_steal');
    if (typeof th.margin === 'number') item(top + 40, COLORS.margin, [5, 4], 'margin < ' + th.margin);
    if (typeof th.steal === 'number') item(top + 56, COLORS.steal, [5, 4], 'steal < ' + th.steal);
    if (R.firstShoot >= 0) item(top + 72, '#ffdd55', [], 'first shoot');
    const F = (x) => Math.round((x - left) / Math.max(1, w - left - right) * (n - 1));
    return { canvas: cv, X, F, top, bottom };
  }
  function niceStep(x) {
    const p = Math.pow(10, Math.floor(Math.log10(Math.max(x, 1e-9))));
    const m = x / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }

  // ---------------------------------------------------------------- loop
  function invalidate() {
    S.dirty = true;
    if (!S.raf) S.raf = requestAnimationFrame(tick);
  }
  function tick(ts) {
    S.raf = 0;
    if (S.error && !S.R) return;
    if (S.playing) {
      if (S.lastTs === null) S.lastTs = ts;
      const dt = Math.min(250, Math.max(0, ts - S.lastTs));
      S.lastTs = ts;
      S.acc += dt * CYCLES_PER_SECOND * S.speed / 1000;
      if (S.acc >= 1) {
        const k = Math.floor(S.acc);
        S.acc -= k;
        const f = Math.min(S.R.n - 1, S.frame + k);
        if (f !== S.frame) { S.frame = f; S.dirty = true; }
        if (f >= S.R.n - 1) { S.playing = false; updatePlayButton(); }
      }
    }
    if (S.dirty) render();
    if (S.playing) S.raf = requestAnimationFrame(tick);
  }
  function now() { render(); }   // synchronous draw for API calls

  // ---------------------------------------------------------------- actions
  function setFrame(i) {
    if (!S.R) return -1;
    const f = Math.max(0, Math.min(S.R.n - 1, Math.round(Number(i)) || 0));
    if (f !== S.frame) { S.frame = f; S.acc = 0; }
    invalidate();
    return S.frame;
  }
  function step(d) { return setFrame(S.frame + d); }
  function play() {
    if (!S.R) return;
    if (S.frame >= S.R.n - 1) setFrame(0);
    S.playing = true; S.lastTs = null; S.acc = 0;
    updatePlayButton();
    invalidate();
  }
  function pause() { S.playing = false; updatePlayButton(); invalidate(); }
  function togglePlay() { if (S.playing) pause(); else play(); }
  function updatePlayButton() {
    el.play.textContent = S.playing ? '❚❚' : '▶';
    el.play.classList.toggle('playing', S.playing);
  }
  function setSpeed(x) {
    let best = SPEEDS[0];
    for (const s of SPEEDS) if (Math.abs(Math.log(s / x)) < Math.abs(Math.log(best / x))) best = s;
    S.speed = best;
    el.speed.value = String(best);
    return best;
  }
  function speedStep(d) {
    const j = SPEEDS.indexOf(S.speed);
    return setSpeed(SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, j + d))]);
  }
  function jump(kind, dir) {
    if (!S.R) return -1;
    const list = KINDS.includes(kind) || kind === 'any' ? S.R.events[kind] : null;
    if (!list) throw new Error('unknown event kind ' + JSON.stringify(kind) + ' (goal, shot, catch, mode, any)');
    let f = -1;
    if (dir > 0) { for (const e of list) if (e > S.frame) { f = e; break; } }
    else { for (let j = list.length - 1; j >= 0; j--) if (list[j] < S.frame) { f = list[j]; break; } }
    if (f >= 0) setFrame(f);
    return f;
  }
  function setKickable(b) { S.showKickable = !!b; el.kickable.checked = S.showKickable; invalidate(); }
  function setOverlay(b) { S.showOverlay = !!b; el.overlay.checked = S.showOverlay; invalidate(); }

  function selectReplay(k) {
    k = Number(k);
    if (!Number.isInteger(k) || k < 0 || k >= S.replays.length) return -1;
    const r = S.replays[k];
    const R = prepare(r);
    S.k = k; S.R = R; S.frame = 0; S.acc = 0;
    if (!R.fit) R.fit = (r.trial || R.P <= 4) ? fitView(R) : { x: 0, y: 0, zoom: 1 };
    S.view = Object.assign({}, R.fit);
    S.plotCache = null; S.markersKey = '';
    el.slider.max = String(R.n - 1);
    el.slider.value = '0';
    if (el.replaySelect.value !== String(k)) el.replaySelect.value = String(k);
    el.replayTitle.textContent = S.replays.length > 1 ? '' : (r.title || '');
    el.replayTitle.title = r.path || r.title || '';
    const tr = r.trial;
    el.trialInfo.textContent = tr ? [tr.pairing, '#' + tr.trial_index, tr.outcome, tr.cause !== tr.outcome ? tr.cause : ''].filter(Boolean).join(' · ') : (r.log_format || '');
    el.overlay.disabled = !R.ann;
    const hadPlot = !el.plotWrap.hidden;
    el.plotWrap.hidden = !R.ann;
    if (hadPlot !== !el.plotWrap.hidden) S.cssW = 0;   // the pitch area changed size
    S.text = {};
    highlightTrialRow();
    invalidate();
    return k;
  }

  // ---------------------------------------------------------------- trials
  function buildTrials() {
    S.trialRows = [];
    S.replays.forEach((r, k) => {
      const t = r.trial;
      if (t && typeof t === 'object') {
        S.trialRows.push({
          replay: k, pairing: String(t.pairing ?? ''), trial_index: t.trial_index ?? null,
          outcome: String(t.outcome ?? ''), cause: String(t.cause ?? ''), cycles: t.cycles ?? null,
          shot_margin: typeof t.shot_margin === 'number' ? t.shot_margin : null, title: r.title || '',
        });
      }
    });
    if (!S.trialRows.length) { el.trials.hidden = true; return; }
    el.trials.hidden = false;
    const fill = (sel, key) => {
      const vals = Array.from(new Set(S.trialRows.map((row) => row[key]))).sort();
      sel.innerHTML = '<option value="">all</option>' + vals.map((v) => '<option value="' + escapeHtml(v) + '">' + escapeHtml(v || '(none)') + '</option>').join('');
      sel.addEventListener('change', () => { S.filter[key] = sel.value; renderTrials(); });
    };
    fill(el.fPairing, 'pairing'); fill(el.fOutcome, 'outcome'); fill(el.fCause, 'cause');
    el.trialTable.tBodies[0].addEventListener('click', (ev) => {
      const tr = ev.target.closest('tr');
      if (tr && tr.dataset.k !== undefined) { selectReplay(Number(tr.dataset.k)); }
    });
    renderTrials();
  }
  function filteredTrials() {
    const f = S.filter;
    return S.trialRows.filter((row) => (!f.pairing || row.pairing === f.pairing) &&
      (!f.outcome || row.outcome === f.outcome) && (!f.cause || row.cause === f.cause));
  }
  function renderTrials() {
    S.shownRows = filteredTrials();
    el.trialCount.textContent = '(' + S.shownRows.length + (S.shownRows.length !== S.trialRows.length ? ' of ' + S.trialRows.length : '') + ')';
    el.trialTable.tBodies[0].innerHTML = S.shownRows.map((row) =>
      '<tr data-k="' + row.replay + '" title="' + escapeHtml(row.title) + '">' +
      '<td>' + escapeHtml(row.pairing) + '</td><td class="num">' + escapeHtml(row.trial_index ?? '') + '</td>' +
      '<td class="outcome-' + escapeHtml(row.outcome) + '">' + escapeHtml(row.outcome) + '</td>' +
      '<td>' + escapeHtml(row.cause) + '</td><td class="num">' + escapeHtml(row.cycles ?? '') + '</td>' +
      '<td class="num">' + fmt(row.shot_margin, 2) + '</td></tr>').join('');
    highlightTrialRow();
  }
  function highlightTrialRow() {
    const body = el.trialTable.tBodies[0];
    for (const tr of body.rows) {
      const cur = Number(tr.dataset.k) === S.k;
      tr.classList.toggle('current', cur);
    }
  }
  function setFilter(f) {
    f = f || {};
    for (const key of ['pairing', 'outcome', 'cause']) {
      if (key in f) {
        S.filter[key] = f[key] === null || f[key] === undefined ? '' : String(f[key]);
        const sel = { pairing: el.fPairing, outcome: el.fOutcome, cause: el.fCause }[key];
        sel.value = S.filter[key];
      }
    }
    renderTrials();
    return S.shownRows.map((r) => Object.assign({}, r));
  }

  // ---------------------------------------------------------------- input
  function onKey(ev) {
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const tag = ev.target && ev.target.tagName;
    if (tag === 'SELECT' || (tag === 'INPUT' && ev.target.type !== 'range' && ev.target.type !== 'checkbox')) return;
    if (!el.help.hidden && (ev.key === 'Escape' || ev.key === '?')) { el.help.hidden = true; ev.preventDefault(); return; }
    if (!S.R) return;
    const k = ev.key;
    let handled = true;
    switch (k) {
      case ' ': togglePlay(); break;
      case 'ArrowRight': step(ev.shiftKey ? 10 : 1); break;
      case 'ArrowLeft': step(ev.shiftKey ? -10 : -1); break;
      case 'Home': setFrame(0); break;
      case 'End': setFrame(S.R.n - 1); break;
      case 'n': jump('any', 1); break;
      case 'p': jump('any', -1); break;
      case 'N': jump('any', -1); break;
      case 'g': case 'G': jump('goal', k === 'g' ? 1 : -1); break;
      case 's': case 'S': jump('shot', k === 's' ? 1 : -1); break;
      case 'c': case 'C': jump('catch', k === 'c' ? 1 : -1); break;
      case 'm': case 'M': jump('mode', k === 'm' ? 1 : -1); break;
      case 'k': case 'K': setKickable(!S.showKickable); break;
      case 'a': case 'A': setOverlay(!S.showOverlay); break;
      case '+': case '=': speedStep(1); break;
      case '-': case '_': speedStep(-1); break;
      case '[': if (S.k > 0) selectReplay(S.k - 1); break;
      case ']': if (S.k < S.replays.length - 1) selectReplay(S.k + 1); break;
      case 'z': case 'Z': {
        const f = S.R.fit || { x: 0, y: 0, zoom: 1 };
        if (S.view.zoom === 1 && f.zoom !== 1) setView(f.x, f.y, f.zoom);
        else if (S.view.zoom !== 1) setView(0, 0, 1);
        else setView(S.R.ball[4 * S.frame], S.R.ball[4 * S.frame + 1], 3);
        break;
      }
      case '?': el.help.hidden = !el.help.hidden; break;
      case 'Escape': el.help.hidden = true; break;
      default: handled = false;
    }
    if (handled) ev.preventDefault();
  }
  function wireControls() {
    document.addEventListener('keydown', onKey);
    el.slider.addEventListener('input', () => { setFrame(Number(el.slider.value)); });
    $('btn-start').addEventListener('click', () => setFrame(0));
    $('btn-end').addEventListener('click', () => setFrame(S.R ? S.R.n - 1 : 0));
    $('btn-back').addEventListener('click', () => step(-1));
    $('btn-fwd').addEventListener('click', () => step(1));
    $('btn-prev-event').addEventListener('click', () => jump(el.jumpKind.value, -1));
    $('btn-next-event').addEventListener('click', () => jump(el.jumpKind.value, 1));
    el.play.addEventListener('click', togglePlay);
    $('btn-help').addEventListener('click', () => { el.help.hidden = !el.help.hidden; });
    el.help.addEventListener('click', () => { el.help.hidden = true; });
    el.speed.innerHTML = SPEEDS.map((s) => '<option value="' + s + '">' + s + 'x</option>').join('');
    el.speed.value = '1';
    el.speed.addEventListener('change', () => setSpeed(Number(el.speed.value)));
    el.kickable.addEventListener('change', () => setKickable(el.kickable.checked));
    el.overlay.addEventListener('change', () => setOverlay(el.overlay.checked));
    el.replaySelect.addEventListener('change', () => selectReplay(Number(el.replaySelect.value)));
    // buttons should not keep focus (space would click them again)
    for (const b of document.querySelectorAll('button, input[type=checkbox]')) b.addEventListener('mouseup', () => b.blur());
    el.canvas.addEventListener('wheel', (ev) => {
      ev.preventDefault();
      const rc = el.canvas.getBoundingClientRect();
      const px = ev.clientX - rc.left, py = ev.clientY - rc.top;
      const fx = fieldX(px), fy = fieldY(py);
      const z = Math.max(1, Math.min(10, S.view.zoom * Math.exp(-ev.deltaY * 0.0015)));
      // keep the field point under the mouse where it is
      const cx = fx - (px / S.scale - VIEW_W / 2) / z, cy = fy - (py / S.scale - VIEW_H / 2) / z;
      setView(cx, cy, z);
    }, { passive: false });
    el.canvas.addEventListener('mousedown', (ev) => {
      if (ev.button !== 0) return;
      S.drag = { x: ev.clientX, y: ev.clientY, vx: S.view.x, vy: S.view.y };
      el.canvas.classList.add('dragging');
    });
    window.addEventListener('mousemove', (ev) => {
      if (!S.drag) return;
      const k = S.scale * S.view.zoom;
      setView(S.drag.vx - (ev.clientX - S.drag.x) / k, S.drag.vy - (ev.clientY - S.drag.y) / k, S.view.zoom);
    });
    window.addEventListener('mouseup', () => { S.drag = null; el.canvas.classList.remove('dragging'); });
    el.canvas.addEventListener('dblclick', () => {
      const f = S.R.fit || { x: 0, y: 0, zoom: 1 };
      if (S.view.x === f.x && S.view.y === f.y && S.view.zoom === f.zoom) setView(0, 0, 1); else setView(f.x, f.y, f.zoom);
    });
    // click or drag on the plot: go to that frame
    const plotSeek = (ev) => {
      if (!S.plotCache || !S.R) return;
      const rc = el.plot.getBoundingClientRect();
      setFrame(Math.max(0, Math.min(S.R.n - 1, S.plotCache.F(ev.clientX - rc.left))));
    };
    el.plot.addEventListener('mousedown', (ev) => { S.plotDrag = true; plotSeek(ev); });
    el.plot.addEventListener('mousemove', (ev) => { if (S.plotDrag) plotSeek(ev); });
    window.addEventListener('mouseup', () => { S.plotDrag = false; });
    const onResize = () => { S.cssW = 0; S.markersKey = ''; S.plotCache = null; invalidate(); };
    if (window.ResizeObserver) new ResizeObserver(onResize).observe(el.wrap);
    window.addEventListener('resize', onResize);
  }

  // ---------------------------------------------------------------- API
  function snapshot() {
    const R = S.R;
    if (!R) return null;
    const i = S.frame, P = R.P, base = i * P;
    const players = [];
    for (let c = 0; c < P; c++) {
      const st = R.state[base + c];
      players.push({
        side: R.players[c].side, unum: R.players[c].unum,
        x: R.pos[2 * (base + c)], y: R.pos[2 * (base + c) + 1], body: R.body[base + c],
        goalie: (st & ST_GOALIE) !== 0, present: st !== 0, kick: (st & ST_KICK) !== 0,
        catch: (st & ST_CATCH) !== 0, tackle: (st & ST_TACKLE) !== 0,
      });
    }
    const ann = currentAnnotation();
    const r = S.replays[S.k];
    return {
      replay: S.k, frame: i, n: R.n, time: R.time[i],
      mode: R.modes[R.mode[i]] !== undefined ? R.modes[R.mode[i]] : null,
      score: [R.score[2 * i], R.score[2 * i + 1]], teams: R.teams.slice(),
      ball: { x: R.ball[4 * i], y: R.ball[4 * i + 1], vx: R.ball[4 * i + 2], vy: R.ball[4 * i + 3] },
      players,
      annotation: ann && S.showOverlay ? ann.a : null, annotationFaded: !!(ann && ann.faded),
      playing: S.playing, speed: S.speed, showKickable: S.showKickable, showOverlay: S.showOverlay,
      view: Object.assign({}, S.view),
      title: r.title || '', trial: r.trial || null,
    };
  }
  api = {
    ready: false, readyAt: null, error: null, warnings: S.warnings,
    replayCount: () => S.replays.length,
    select: (k) => { const r = selectReplay(k); if (r >= 0) now(); return r; },
    seek: (i) => { const f = setFrame(i); now(); return f; },
    seekTime: (t) => {
      if (!S.R) return -1;
      t = Number(t);
      let f = S.R.firstFrame.has(t) ? S.R.firstFrame.get(t) : -1;
      if (f < 0) for (let i = 0; i < S.R.n; i++) if (S.R.time[i] > t) { f = i; break; }
      if (f >= 0) { setFrame(f); now(); }
      return f;
    },
    play: () => { play(); },
    pause: () => { pause(); now(); },
    setSpeed: (x) => setSpeed(Number(x)),
    next: (kind) => { const f = jump(kind || 'any', 1); now(); return f; },
    prev: (kind) => { const f = jump(kind || 'any', -1); now(); return f; },
    events: (kind) => (S.R && S.R.events[kind || 'any'] ? S.R.events[kind || 'any'].slice() : []),
    state: () => snapshot(),
    toCanvas: (x, y) => ({ x: cssX(x), y: cssY(y) }),
    setView: (v) => { v = v || {}; const r = setView(v.x ?? S.view.x, v.y ?? S.view.y, v.zoom ?? S.view.zoom); now(); return r; },
    fit: (full) => { const v = full ? { x: 0, y: 0, zoom: 1 } : fitView(S.R); const r = setView(v.x, v.y, v.zoom); now(); return r; },
    setKickable: (b) => { setKickable(b); now(); },
    setOverlay: (b) => { setOverlay(b); now(); },
    trials: () => S.shownRows.map((r) => Object.assign({}, r)),
    setFilter: (f) => setFilter(f),
    openTrial: (j) => { const row = S.shownRows[j]; if (!row) return -1; selectReplay(row.replay); now(); return row.replay; },
    stats: () => ({ setupMs: S.setupMs, draws: S.draws, lastDrawMs: S.lastDrawMs, meanDrawMs: S.draws ? S.drawMsSum / S.draws : 0 }),
    redraw: () => { S.cssW = 0; now(); },
  };
  window.imbbopViewer = api;

  // ---------------------------------------------------------------- setup
  function setup() {
    const node = document.getElementById('imbbop-data');
    if (!node) throw new Error('the page has no data element (#imbbop-data)');
    let data;
    try {
      data = JSON.parse(node.textContent);
    } catch (e) {
      const t = node.textContent.trim();
      throw new Error('the data is not valid JSON (' + e.message + ')' + (t.startsWith('/*') ? ': the page was not filled in by imbbop view' : ''));
    }
    if (!data || typeof data !== 'object' || Array.isArray(data)) throw new Error('the data is not a JSON object');
    S.data = data;
    if (isArr(data.errors)) {
      for (const e of data.errors) {
        if (e && typeof e === 'object') S.warnings.push((e.path ? e.path + ': ' : '') + (e.message || JSON.stringify(e)));
        else S.warnings.push(String(e));
      }
    }
    if (data.format !== 'imbbop-view') throw new Error('the data format is ' + JSON.stringify(data.format) + ', not "imbbop-view"');
    if (data.version !== 1) throw new Error('the data version is ' + JSON.stringify(data.version) + '; this viewer reads version 1');
    if (!isArr(data.replays)) throw new Error('the data has no "replays" list');
    data.replays.forEach((r, k) => {
      try { checkReplay(r); S.replays.push(r); }
      catch (e) { S.warnings.push('replay ' + (k + 1) + ' (' + ((r && (r.path || r.title)) || 'untitled') + '): ' + e.message + '; not shown'); }
    });
    if (!S.replays.length) {
      throw new Error(data.replays.length ? 'none of the replays could be shown' : 'there are no replays to show' + (S.warnings.length ? ' (every input failed to load)' : ''));
    }
    el.replaySelect.innerHTML = S.replays.map((r, k) => '<option value="' + k + '">' + escapeHtml((k + 1) + '. ' + (r.title || r.path || 'replay')) + '</option>').join('');
    el.replaySelect.hidden = S.replays.length < 2;
    wireControls();
    buildTrials();
    showMessages();
    selectReplay(0);
    render();
  }
  try {
    setup();
  } catch (e) {
    fail(e && e.message ? e.message : String(e));
  }
})();
