/*
 * Copyright (c) 2026 The LiveMail authors
 *
 * Permission to use, copy, modify, and distribute this software for any
 * purpose with or without fee is hereby granted, provided that the above
 * copyright notice and this permission notice appear in all copies.
 *
 * THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 * WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 * MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 * ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 * WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 * ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 * OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.
 */

/*
 * The .fba decoder (livemail-fba(5)) in plain JavaScript, for the page's
 * player and for node: LmFba.decode(Uint8Array) gives the frames exactly
 * as core/mpeg4/fba.c's fba_decode() does, or throws an Error.
 */
(function (root) {
	"use strict";

	var NFAP = 68, NVIS = 15, NEXPR = 7, EXP_MAX = 20, NTRACKS = 6;
	var MIN_BYTES = 4 + 1 + 1 + 3 + 3 + 1 + 1 + 4,
	    MAX_FRAMES = 100000, MAX_FPS = 1000, BLEND_MAX = 63, PAD = 4,
	    COUNT_MAX = 60, VERSION = 3, BLEND_STEP = 9, VOWEL = 10,
	    SLOW_TRACK = 2, MAX_QUANT = 127;
	/* Table C-1: group, quantisation step, |max| = step x qmax. */
	var GROUP = [0, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2,
	    3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5,
	    5, 5, 6, 6, 6, 6, 6, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9,
	    9, 9, 10, 10, 10, 10];
	var STEP = [0, 1, 1, 4, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 1, 1, 1, 1,
	    1, 1, 1, 1, 128, 128, 128, 128, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 1,
	    1, 2, 2, 2, 2, 1, 1, 1, 1, 512, 170, 170, 170, 2, 2, 2, 2, 2, 2,
	    2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 1];
	var QMAX = [0, 0, 0, 1080, 600, 1860, 600, 600, 600, 600, 1860, 1860,
	    600, 600, 600, 1080, 1080, 1080, 420, 1080, 1080, 600, 600, 1200,
	    1200, 900, 900, 600, 600, 420, 420, 900, 900, 900, 900, 900, 900,
	    900, 900, 900, 900, 600, 600, 1080, 1080, 1080, 1080, 300, 1860,
	    1860, 1860, 600, 1860, 600, 600, 600, 600, 1860, 1860, 600, 600,
	    540, 540, 680, 900, 900, 900, 900, 900];

	function fail(msg) {
		throw new Error("fba: " + msg);
	}

	var crcTable = null;
	function crc32(u8, n) {
		var c, i, k;
		if (crcTable === null) {
			crcTable = new Int32Array(256);
			for (i = 0; i < 256; i++) {
				c = i;
				for (k = 0; k < 8; k++)
					c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
				crcTable[i] = c;
			}
		}
		c = -1;
		for (i = 0; i < n; i++)
			c = crcTable[(c ^ u8[i]) & 0xff] ^ (c >>> 8);
		return (c ^ -1) >>> 0;
	}

	function get24(u8, p) {
		return (u8[p] << 16) + (u8[p + 1] << 8) + u8[p + 2];
	}

	function get32(u8, p) {
		return u8[p] * 16777216 + get24(u8, p + 1);
	}

	/* Contexts of two counts, zeros high and ones low: fba_bit(). */
	function probs(n) {
		return new Uint16Array(n);
	}

	function imodel() {
		return { zero: probs(1), sign: probs(1), exp: probs(EXP_MAX),
		    mant: probs(EXP_MAX + 1) };
	}

	function models() {
		var m = { map: probs(1), tdef: probs(1), dlim: probs(NTRACKS),
		    copy: probs(4), copyp: probs(1), mprev: probs(1),
		    mdef: probs(1), copyk: imodel(), mult: imodel(),
		    bstep: imodel(), maskSame: probs(1), mask: [], smooth: [],
		    dist: [], abs: [], dif: [], vpred: [],
		    visSame: probs(2), visS1p2: probs(1), visS1p1: probs(1),
		    visS1: [probs(16), probs(16)], visS2eq: probs(1),
		    visS2p: probs(1), visS2: [probs(16), probs(16)],
		    visBp: probs(1), visBlend: probs(64),
		    visDef: probs(1), expSame: probs(1), expFsame: probs(6),
		    expSel: [probs(8), probs(8)], expInt: [probs(64),
		    probs(64)], expBit: probs(2) }, j;
		for (j = 0; j <= NFAP; j++) {
			m.mask.push(probs(2));
			m.abs.push(imodel());
			m.dif.push([imodel(), imodel(), imodel()]);
			m.vpred.push([imodel(), imodel(), imodel()]);
		}
		for (j = 0; j < NTRACKS; j++) {
			m.smooth.push(probs(2));
			m.dist.push(imodel());
		}
		return m;
	}

	/* LZMA's binary range decoder, as fba_bit(). */
	function Rc(u8, pos, len) {
		this.u8 = u8;
		this.pos = pos;
		this.end = pos + len;
		this.bad = 0;
		this.range = 0xffffffff;
		this.code = 0;
	}
	Rc.prototype.byte = function () {
		if (this.pos >= this.end) {
			if (++this.pos > this.end + PAD)
				this.bad = 1;
			return 0;
		}
		return this.u8[this.pos++];
	};
	Rc.prototype.bit = function (p, k) {
		var n0 = p[k] >>> 8, n1 = p[k] & 0xff, bound, b;
		bound = (this.range >>> 12) * Math.floor((2 * n0 + 1) * 4096 /
		    (2 * (n0 + n1) + 2));
		if (this.code >= bound) {
			this.code -= bound;
			this.range -= bound;
			n1++;
			b = 1;
		} else {
			this.range = bound;
			n0++;
			b = 0;
		}
		if (n0 + n1 > COUNT_MAX) {
			n0 = (n0 + 1) >>> 1;
			n1 = (n1 + 1) >>> 1;
		}
		p[k] = n0 << 8 | n1;
		while (this.range < 0x1000000) {
			this.range = (this.range * 256) >>> 0;
			this.code = ((this.code * 256) >>> 0) + this.byte();
		}
		return b;
	};
	Rc.prototype.tree = function (p, nbits) {
		var m = 1, i;
		for (i = 0; i < nbits; i++)
			m = (m << 1) | this.bit(p, m);
		return m - (1 << nbits);
	};
	/* As fba_int(), and fba_uint() with nosign (no sign bit). */
	Rc.prototype.int = function (m, nosign) {
		var neg = 0, e, t, r;
		if (!this.bit(m.zero, 0))
			return 0;
		if (!nosign)
			neg = this.bit(m.sign, 0);
		for (t = 0; t < EXP_MAX; t++)
			if (!this.bit(m.exp, t))
				break;
		e = t;
		r = 1;
		for (t = e - 1; t >= 0; t--)
			r = r * 2 + this.bit(m.mant, e);
		return neg ? -r : r;
	};

	/* Round half away from zero of num / den, den > 0 (exact below 2^53). */
	function divRound(num, den) {
		return num >= 0 ? Math.floor((2 * num + den) / (2 * den)) :
		    -Math.floor((-2 * num + den) / (2 * den));
	}

	function interp(va, vb, a, b, i, smooth) {
		var k = i - a, n = b - a;
		if (!smooth)
			return va + divRound((vb - va) * k, n);
		return va + divRound((vb - va) * k * k * (3 * n - 2 * k),
		    n * n * n);
	}

	/* As fba_track(): 0 FAP 1-2, 1 mouth, 2 eyes, 3 brows, 4 head, 5 rest. */
	function track(j) {
		switch (GROUP[j]) {
		case 1: return 0;
		case 2: case 6: case 8: return 1;
		case 3: return 2;
		case 4: return 3;
		case 7: return 4;
		default: return 5;
		}
	}

	function mouth(j) {
		var g = GROUP[j];
		return g === 2 || g === 6 || g === 8;
	}

	/* As fba_default_quant(). */
	function defaultQuant(j) {
		switch (j) {
		case 5: case 17: return 96;
		case 6: return 80;
		case 35: return 72;
		}
		switch (GROUP[j]) {
		case 2: case 8: return 64;
		case 3: return STEP[j] === 128 ? 4 : MAX_QUANT;
		case 4: return 48;
		case 7: return 6;
		default: return 8;
		}
	}

	/* As fba_partner(). */
	function partner(j) {
		if (j >= 51 && j <= 60)
			return j - 47;
		switch (j) {
		case 8: case 9: return 4;
		case 10: case 11: return 5;
		case 33: return 31;
		case 7: case 13: case 20: case 22: case 24: case 26: case 28:
		case 30: case 32: case 34: case 36: case 38: case 40: case 42:
		case 62: case 66: case 68:
			return j - 1;
		default: return 0;
		}
	}

	function keyLimit(c, i) {
		var lim = (Math.floor(i / c.intra) + 1) * c.intra;
		if (lim > c.nframes - 1)
			lim = c.nframes - 1;
		if (lim > i + c.gap)
			lim = i + c.gap;
		return lim;
	}

	function newFrame() {
		return { set: new Uint8Array(NFAP + 1),
		    value: new Int32Array(NFAP + 1),
		    viseme: { select1: 0, select2: 0, blend: 0, def: 0 },
		    expression: { select1: 0, intensity1: 0, select2: 0,
		    intensity2: 0, init_face: 0, def: 0 } };
	}

	function header(u8, len, c) {
		var pos, n, name = "", fpsm, nframes, two, j;
		if (u8[4] !== VERSION)
			fail("version " + u8[4] + ", not " + VERSION);
		n = u8[5];
		if (n + MIN_BYTES > len)
			fail("name of " + n + " bytes past the end");
		for (j = 0; j < n; j++) {
			if (u8[6 + j] < 0x21 || u8[6 + j] > 0x7e)
				fail("name: not printable bytes without white " +
				    "space");
			name += String.fromCharCode(u8[6 + j]);
		}
		if (n === 0)
			name = "livemail";
		pos = 6 + n;
		fpsm = get24(u8, pos);
		nframes = get24(u8, pos + 3);
		c.intra = u8[pos + 6];
		c.gap = u8[pos + 7];
		pos += 8;
		if (fpsm < 10 || fpsm > 1000 * MAX_FPS)
			fail("frame rate " + fpsm + "/1000 out of range");
		if (nframes < 1 || nframes > MAX_FRAMES)
			fail(nframes + " frames, not 1.." + MAX_FRAMES);
		two = Math.max(1, Math.floor(2 * fpsm / 1000));
		if (c.intra < 1 || c.intra > two)
			fail("intra period " + c.intra + ": not 1.." + two +
			    " frames (2 s)");
		if (c.gap < 1 || c.gap > c.intra)
			fail("gap " + c.gap + ": not 1.." + c.intra);
		c.name = name;
		c.fps = fpsm / 1000;
		c.nframes = nframes;
		return pos;
	}

	/* As fba_speech_fap(): the FAPs the map is coded against. */
	function speechFap(j) {
		return j === 1 || (j >= 3 && j <= 13) || j === 16 ||
		    j === 17 || (j >= 19 && j <= 22) || (j >= 31 && j <= 36) ||
		    (j >= 48 && j <= 60) ? 1 : 0;
	}

	/* As fba_default_table(). */
	function defaultTable(c) {
		var j, p;
		if (c.map[1])
			c.bstep = BLEND_STEP;
		for (j = 3; j <= NFAP; j++) {
			if (!c.map[j])
				continue;
			if ((p = partner(j)) !== 0 && c.copy[p])
				p = c.copy[p];
			if (p !== 0 && c.map[p]) {
				c.copy[j] = p;
				c.step[j] = c.step[p];
			} else
				c.step[j] = defaultQuant(j) * STEP[j];
		}
	}

	/* As fba_sym_table(): the map, then the default table or each FAP's. */
	function symTable(c) {
		var rc = c.rc, j;
		for (j = 1; j <= NFAP; j++)
			c.map[j] = speechFap(j) ^ rc.bit(c.m.map, 0);
		if (rc.bit(c.m.tdef, 0))
			defaultTable(c);
		else
			symSteps(c);
		c.live = [c.map[1] || c.map[2], 0, 0, 0, 0, 0];
		for (j = 3; j <= NFAP; j++)
			if (c.map[j] && !c.copy[j])
				c.live[track(j)] = 1;
	}

	/* As fba_sym_steps(): copies and step multipliers. */
	function symSteps(c) {
		var rc = c.rc, m = c.m, j, k, p, prevc = 0, prevm = 0, v;
		if (c.map[1]) {
			c.bstep = 1 + rc.int(m.bstep);
			if (c.bstep < 1 || c.bstep > BLEND_MAX) {
				rc.bad = 2;
				c.bstep = 1;
			}
		}
		for (j = 3; j <= NFAP; j++) {
			if (!c.map[j])
				continue;
			if ((p = partner(j)) !== 0 && c.copy[p])
				p = c.copy[p];
			if (p !== 0 && !c.map[p])
				p = 0;
			prevc = rc.bit(m.copy, (p !== 0 ? 2 : 0) + prevc);
			if (prevc) {
				if (p !== 0 && rc.bit(m.copyp, 0))
					k = p;
				else
					k = j - 1 - rc.int(m.copyk);
				if (k < 3 || k >= j || !c.map[k] || c.copy[k]) {
					rc.bad = 2;
					k = 3;
				}
				c.copy[j] = k;
				c.step[j] = c.step[k];
				continue;
			}
			if (rc.bit(m.mprev, 0))
				v = prevm;
			else if (rc.bit(m.mdef, 0))
				v = defaultQuant(j);
			else
				v = prevm + rc.int(m.mult);
			if (v < 0 || v > 127) {
				rc.bad = 2;
				v = 1;
			}
			c.step[j] = v ? v * STEP[j] : 1;
			prevm = v;
		}
	}

	function symMask(c, i, f) {
		var rc = c.rc, j, same;
		if (i === 0)
			c.pset.set(c.map);
		same = rc.bit(c.m.maskSame, 0);
		for (j = 1; j <= NFAP; j++) {
			if (same)
				f.set[j] = c.pset[j];
			else if (c.map[j])
				f.set[j] = rc.bit(c.m.mask[j], c.pset[j]);
			else
				f.set[j] = 0;
		}
		c.pset.set(f.set);
	}

	/* As fba_unexclude(): a rank among the visemes but a and b. */
	function unexclude(r, a, b) {
		var lo = Math.min(a, b), hi = Math.max(a, b);
		if (r >= lo)
			r++;
		if (hi !== lo && r >= hi)
			r++;
		return r;
	}

	function symViseme(c, v) {
		var m = c.m, rc = c.rc, p = c.pv, bq,
		    vc = p.select2 >= VOWEL ? 1 : 0;
		if (rc.bit(m.visSame, c.pvchanged)) {
			v.select1 = p.select1; v.select2 = p.select2;
			v.blend = p.blend; v.def = p.def;
			c.pvchanged = 0;
			return;
		}
		c.pvchanged = 1;
		if (rc.bit(m.visS1p2, 0))
			v.select1 = p.select2;
		else if (p.select1 !== p.select2 && rc.bit(m.visS1p1, 0))
			v.select1 = p.select1;
		else
			v.select1 = unexclude(rc.tree(m.visS1[vc], 4), p.select1,
			    p.select2);
		if (v.select1 >= NVIS) {
			rc.bad = 2;
			v.select1 = 0;
		}
		if (rc.bit(m.visS2eq, 0))
			v.select2 = v.select1;
		else if (rc.bit(m.visS2p, 0))
			v.select2 = p.select2;
		else
			v.select2 = rc.tree(m.visS2[vc], 4);
		if (v.select2 >= NVIS) {
			rc.bad = 2;
			v.select2 = 0;
		}
		if (rc.bit(m.visBp, 0))
			v.blend = p.blend;
		else {
			bq = rc.tree(m.visBlend, 6);
			if ((bq - 1) * c.bstep >= BLEND_MAX) {
				rc.bad = 2;
				bq = 0;
			}
			v.blend = Math.min(BLEND_MAX, bq * c.bstep);
		}
		v.def = rc.bit(m.visDef, 0);
		c.pv = { select1: v.select1, select2: v.select2,
		    blend: v.blend, def: v.def };
	}

	var EFIELDS = ["select1", "intensity1", "select2", "intensity2",
	    "init_face", "def"];
	function symExpression(c, e) {
		var m = c.m, rc = c.rc, p = c.pe, k, f;
		if (rc.bit(m.expSame, 0)) {
			for (k = 0; k < 6; k++)
				e[EFIELDS[k]] = p[EFIELDS[k]];
			return;
		}
		for (k = 0; k < 6; k++) {
			f = EFIELDS[k];
			if (rc.bit(m.expFsame, k)) {
				e[f] = p[f];
				continue;
			}
			if (k === 0 || k === 2) {
				e[f] = rc.tree(m.expSel[k >> 1], 3);
				if (e[f] >= NEXPR) {
					rc.bad = 2;
					e[f] = 0;
				}
			} else if (k === 1 || k === 3)
				e[f] = rc.tree(m.expInt[k >> 1], 6);
			else
				e[f] = rc.bit(m.expBit, k - 4);
		}
		for (k = 0; k < 6; k++)
			p[EFIELDS[k]] = e[EFIELDS[k]];
	}

	function vpredict(c, f, j) {
		var v = f.viseme, b = v.blend;
		if (!f.set[1] || !mouth(j) || !c.vknown[v.select1][j] ||
		    !c.vknown[v.select2][j])
			return null;
		/* As C's int64 division: truncation toward zero. */
		return Math.trunc((c.vtab[v.select1][j] * b +
		    c.vtab[v.select2][j] * (63 - b) + 31) / 63);
	}

	function vlearn(c, f, q) {
		var v = f.viseme, j, k;
		if (!f.set[1])
			return;
		if (v.select1 === v.select2 || v.blend === 63)
			k = v.select1;
		else if (v.blend === 0)
			k = v.select2;
		else
			return;
		for (j = 3; j <= NFAP; j++)
			if (f.set[j] && !c.copy[j] && mouth(j)) {
				c.vtab[k][j] = q[j];
				c.vknown[k][j] = 1;
			}
	}

	function symValues(c, i, t, f, q) {
		var m = c.m, rc = c.rc, j, pred, r, ctx = 0,
		    intra = i % c.intra === 0,
		    vis = (t === 0 || c.lastkey[0] === i) && f.set[1];
		if (t === 0 && f.set[1])
			symViseme(c, f.viseme);
		if (t === 0 && f.set[2])
			symExpression(c, f.expression);
		for (j = 3; j <= NFAP; j++) {
			if (track(j) !== t || !f.set[j] || c.copy[j])
				continue;
			if (intra)
				q[j] = rc.int(m.abs[j]);
			else if (vis && (pred = vpredict(c, f, j)) !== null) {
				r = rc.int(m.vpred[j][ctx]);
				q[j] = pred + r;
				ctx = r < 0 ? 1 : r > 0 ? 2 : 0;
			} else if (c.pknown[j]) {
				r = rc.int(m.dif[j][ctx]);
				q[j] = c.pq[j] + r;
				ctx = r < 0 ? 1 : r > 0 ? 2 : 0;
			} else
				q[j] = rc.int(m.abs[j]);
			c.pq[j] = q[j];
		}
		for (j = 3; j <= NFAP; j++)
			if (track(j) === t)
				c.pknown[j] = f.set[j];
		if (t === 1 && vis)
			vlearn(c, f, q);
	}

	/* As fba_sym_frame(): key[t] 0 none, 1 linear, 2 smooth. */
	function symFrame(c, i, f, q, key) {
		var rc = c.rc, t, smooth, d, lim;
		symMask(c, i, f);
		for (t = 0; t < NTRACKS; t++) {
			if (i !== c.next[t]) {
				key[t] = 0;
				continue;
			}
			smooth = 0;
			if (i > 0 && i - c.lastkey[t] > 1) {
				smooth = rc.bit(c.m.smooth[t], c.psmooth[t]);
				c.psmooth[t] = smooth;
			}
			key[t] = 1 + smooth;
			symValues(c, i, t, f, q);
			c.lastkey[t] = i;
			if (i + 1 === c.nframes)
				continue;
			if (!c.live[t]) {
				c.next[t] = Infinity;
				continue;
			}
			lim = keyLimit(c, i);
			if (t >= SLOW_TRACK && rc.bit(c.m.dlim, t))
				d = lim - i;
			else
				d = 1 + rc.int(c.m.dist[t], true);
			if (d < 1 || d > lim - i) {
				rc.bad = 2;
				d = lim - i;
			}
			c.next[t] = i + d;
		}
	}

	function checkDecoded(c, i, f, q, key) {
		var j, v;
		if (c.rc.bad === 1)
			fail("frame " + i + ": the payload ends early");
		if (c.rc.bad)
			fail("frame " + i + ": corrupt payload");
		for (j = 3; j <= NFAP; j++) {
			if (!f.set[j] || c.copy[j] || !key[track(j)])
				continue;
			v = q[j] * c.step[j];
			if (v > STEP[j] * QMAX[j] || v < -STEP[j] * QMAX[j])
				fail("frame " + i + ": FAP " + j +
				    " out of range");
			f.value[j] = v;
		}
	}

	function vpure(v) {
		if (v.select1 === v.select2 || v.blend === BLEND_MAX)
			return v.select1;
		if (v.blend === 0)
			return v.select2;
		return -1;
	}

	/* As fba_vrebuild(); false where it cannot be rebuilt. */
	function vrebuild(va, vb, a, b, i, sm, out) {
		var pa = vpure(va), pb = vpure(vb);
		if (va.def !== vb.def)
			return false;
		out.def = va.def;
		if (pa >= 0 && pb >= 0) {
			out.select1 = pa;
			out.select2 = pb;
			out.blend = pa === pb ? BLEND_MAX :
			    interp(BLEND_MAX, 0, a, b, i, sm);
			return true;
		}
		if (va.select1 !== vb.select1 || va.select2 !== vb.select2)
			return false;
		out.select1 = va.select1;
		out.select2 = va.select2;
		out.blend = interp(va.blend, vb.blend, a, b, i, sm);
		return true;
	}

	function erebuild(ea, eb, a, b, i, sm, out) {
		var k;
		if (ea.select1 !== eb.select1 || ea.select2 !== eb.select2 ||
		    ea.init_face !== eb.init_face || ea.def !== eb.def)
			return false;
		for (k in ea)
			out[k] = ea[k];
		out.intensity1 = interp(ea.intensity1, eb.intensity1, a, b, i,
		    sm);
		out.intensity2 = interp(ea.intensity2, eb.intensity2, a, b, i,
		    sm);
		return true;
	}

	function trackMaskEq(x, y, t) {
		var j;
		for (j = 1; j <= NFAP; j++)
			if (track(j) === t && x.set[j] !== y.set[j])
				return false;
		return true;
	}

	function rebuildSeg(c, frames, t, a, b, sm) {
		var fa = frames[a], fb = frames[b], f, i, j;
		for (i = a + 1; i <= b; i++)
			if (!trackMaskEq(fa, frames[i], t))
				return false;
		for (i = a + 1; i < b; i++) {
			f = frames[i];
			if (t === 0 && fa.set[1] && !vrebuild(fa.viseme,
			    fb.viseme, a, b, i, sm, f.viseme))
				return false;
			if (t === 0 && fa.set[2] && !erebuild(fa.expression,
			    fb.expression, a, b, i, sm, f.expression))
				return false;
			for (j = 3; j <= NFAP; j++)
				if (track(j) === t && fa.set[j] && !c.copy[j])
					f.value[j] = interp(fa.value[j],
					    fb.value[j], a, b, i, sm);
		}
		return true;
	}

	function rebuild(c, frames, keys) {
		var a, b, i, j, k, t, m, f, n = frames.length;
		for (t = 0; t < NTRACKS; t++)
			for (a = 0, b = 1; b < n; b++) {
				if ((m = keys[b * NTRACKS + t]) === 0)
					continue;
				if (b > a + 1 && !rebuildSeg(c, frames, t, a, b,
				    m === 2))
					fail("frames " + a + ".." + b + ": the " +
					    "mask or a viseme changes between " +
					    "keys");
				a = b;
			}
		for (i = 0; i < n; i++) {
			f = frames[i];
			if (!f.set[1])
				f.viseme = { select1: 0, select2: 0, blend: 0,
				    def: 0 };
			if (!f.set[2])
				f.expression = { select1: 0, intensity1: 0,
				    select2: 0, intensity2: 0, init_face: 0,
				    def: 0 };
			for (j = 3; j <= NFAP; j++) {
				if (!f.set[j])
					f.value[j] = 0;
				if (!f.set[j] || !(k = c.copy[j]))
					continue;
				if (!f.set[k])
					fail("frame " + i + ": FAP " + j +
					    " copies FAP " + k + ", which is " +
					    "not set");
				f.value[j] = f.value[k];
			}
			checkFrame(f, i);
		}
	}

	/* fap_frame_check(): what interpolation could still break. */
	function checkFrame(f, i) {
		var v = f.viseme, e = f.expression, j;
		if (f.set[1] && (v.blend < 0 || v.blend > 63))
			fail("frame " + i + ": viseme_blend out of range");
		if (f.set[2] && (e.intensity1 < 0 || e.intensity1 > 63 ||
		    e.intensity2 < 0 || e.intensity2 > 63))
			fail("frame " + i + ": expression_intensity out of " +
			    "range");
		for (j = 3; j <= NFAP; j++)
			if (f.set[j] && (f.value[j] > STEP[j] * QMAX[j] ||
			    f.value[j] < -STEP[j] * QMAX[j]))
				fail("frame " + i + ": FAP " + j +
				    " out of range");
	}

	function decode(u8) {
		var len, c, pos, i, frames = [], q, f, keys, key;
		if (!(u8 instanceof Uint8Array))
			u8 = new Uint8Array(u8);
		len = u8.length;
		if (len < 4 || u8[0] !== 0x4c || u8[1] !== 0x46 ||
		    u8[2] !== 0x42 || u8[3] !== 0x41)
			fail("not a .fba stream (no magic)");
		if (len < MIN_BYTES || len > 16 * 1024 * 1024)
			fail(len + " bytes: not " + MIN_BYTES + "..16 MiB");
		if (get32(u8, len - 4) !== crc32(u8, len - 4))
			fail("check sum mismatch: truncated or corrupt");
		c = { map: new Uint8Array(NFAP + 1),
		    copy: new Uint8Array(NFAP + 1),
		    step: new Int32Array(NFAP + 1), bstep: 0,
		    pset: new Uint8Array(NFAP + 1),
		    pq: new Int32Array(NFAP + 1),
		    pknown: new Uint8Array(NFAP + 1),
		    lastkey: new Array(NTRACKS).fill(0),
		    next: new Array(NTRACKS).fill(0),
		    psmooth: new Array(NTRACKS).fill(0),
		    pv: { select1: 0, select2: 0, blend: 0, def: 0 },
		    pe: { select1: 0, intensity1: 0, select2: 0,
		    intensity2: 0, init_face: 0, def: 0 },
		    pvchanged: 0, vtab: [], vknown: [] };
		for (i = 0; i < NVIS; i++) {
			c.vtab.push(new Int32Array(NFAP + 1));
			c.vknown.push(new Uint8Array(NFAP + 1));
		}
		pos = header(u8, len, c);
		c.m = models();
		c.rc = new Rc(u8, pos, len - 4 - pos);
		for (i = 0; i < 4; i++)
			c.rc.code = ((c.rc.code * 256) >>> 0) + c.rc.byte();
		symTable(c);
		if (c.rc.bad)
			fail("payload: corrupt FAP table");
		keys = new Uint8Array(c.nframes * NTRACKS);
		for (i = 0; i < c.nframes; i++) {
			f = newFrame();
			q = new Int32Array(NFAP + 1);
			key = keys.subarray(i * NTRACKS, (i + 1) * NTRACKS);
			symFrame(c, i, f, q, key);
			checkDecoded(c, i, f, q, key);
			frames.push(f);
		}
		if (c.rc.pos < c.rc.end)
			fail("payload: " + (c.rc.end - c.rc.pos) +
			    " bytes left over");
		if (c.rc.pos > c.rc.end && c.rc.end > pos &&
		    u8[c.rc.end - 1] === 0)
			fail("payload: ends in a zero byte where zeros are " +
			    "left off");
		rebuild(c, frames, keys);
		return { name: c.name, fps: c.fps, nframes: c.nframes,
		    frames: frames };
	}

	var LmFba = { decode: decode, crc32: crc32 };
	if (typeof module !== "undefined" && module.exports)
		module.exports = LmFba;
	else
		root.LmFba = LmFba;
})(typeof window !== "undefined" ? window : this);
