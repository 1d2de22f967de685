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
 * The 3D message player of the HTML5 message page: WebGL 1, no library.
 * It loads the character's face.glb (livemail-glb(5)), the message's FAP
 * stream (.fba, decoded by wml/fba.js) and its speech (Ogg/Opus, M4A),
 * deforms the face for each frame exactly as face_model_deform() does
 * (pieces of the FAP tables as morph targets, visemes and expressions
 * from the model's tables, rotations about their pivots), lights it as
 * `livemail render --mode 3d` does, and keeps the frames on the audio's
 * clock. Drag or touch turns the head. Without WebGL the page keeps its
 * video. No inline script or style, no eval: it is served as /player.js.
 */
(function (root) {
	"use strict";

	var NFAP = 68, SIZE = 512, TURN_YAW = 60, TURN_PITCH = 30;

	/* GLB: the JSON and BIN chunks (glTF 2.0, "GLB File Format"). */
	function parseGlb(buf) {
		var dv = new DataView(buf), len, jl, json, bin = null, off;

		if (buf.byteLength < 20 || dv.getUint32(0, true) !== 0x46546c67 ||
		    dv.getUint32(4, true) !== 2)
			throw new Error("glb: not glTF 2.0 binary");
		len = Math.min(dv.getUint32(8, true), buf.byteLength);
		jl = dv.getUint32(12, true);
		if (dv.getUint32(16, true) !== 0x4e4f534a || 20 + jl > len)
			throw new Error("glb: no JSON chunk");
		json = JSON.parse(new TextDecoder().decode(
		    new Uint8Array(buf, 20, jl)));
		off = 20 + jl;
		if (off + 8 <= len && dv.getUint32(off + 4, true) === 0x004e4942)
			bin = new Uint8Array(buf, off + 8,
			    Math.min(dv.getUint32(off, true), len - off - 8));
		if (bin === null)
			throw new Error("glb: no BIN chunk");
		return { json: json, bin: bin };
	}

	var NCOMP = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT4: 16 };
	var CTYPE = {
		5120: [Int8Array, 1, 127], 5121: [Uint8Array, 1, 255],
		5122: [Int16Array, 2, 32767], 5123: [Uint16Array, 2, 65535],
		5125: [Uint32Array, 4, 0], 5126: [Float32Array, 4, 0]
	};

	/* count x k numbers of a view (or sparse block), as floats. */
	function readRaw(g, view, off, ctype, count, k, stride, norm) {
		var bv = g.json.bufferViews[view], t = CTYPE[ctype];
		var dv = new DataView(g.bin.buffer, g.bin.byteOffset +
		    (bv.byteOffset || 0) + (off || 0));
		var st = stride || t[1] * k, out = new Float32Array(count * k);
		var i, c, p, v;

		if ((bv.byteOffset || 0) + (off || 0) + (count - 1) * st +
		    t[1] * k > g.bin.byteLength + 0 || count < 0)
			throw new Error("glb: accessor beyond the buffer");
		for (i = 0; i < count; i++)
			for (c = 0; c < k; c++) {
				p = i * st + c * t[1];
				switch (ctype) {
				case 5120: v = dv.getInt8(p); break;
				case 5121: v = dv.getUint8(p); break;
				case 5122: v = dv.getInt16(p, true); break;
				case 5123: v = dv.getUint16(p, true); break;
				case 5125: v = dv.getUint32(p, true); break;
				default: v = dv.getFloat32(p, true);
				}
				out[i * k + c] = norm ? Math.max(v / t[2], -1) : v;
			}
		return out;
	}

	/* An accessor: { k, count, data (dense), sparse: {idx, val} }. */
	function accessor(g, n) {
		var a = g.json.accessors[n], k = NCOMP[a.type], r, s, bv;

		r = { k: k, count: a.count, sparse: null };
		if (a.bufferView !== undefined) {
			bv = g.json.bufferViews[a.bufferView];
			r.data = readRaw(g, a.bufferView, a.byteOffset,
			    a.componentType, a.count, k, bv.byteStride,
			    a.normalized);
		} else
			r.data = new Float32Array(a.count * k);
		if (a.sparse) {
			s = a.sparse;
			r.sparse = {
				idx: readRaw(g, s.indices.bufferView,
				    s.indices.byteOffset, s.indices.componentType,
				    s.count, 1),
				val: readRaw(g, s.values.bufferView,
				    s.values.byteOffset, a.componentType, s.count,
				    k, 0, a.normalized)
			};
			for (var i = 0; i < s.count; i++)
				for (var c = 0; c < k; c++)
					r.data[r.sparse.idx[i] * k + c] =
					    r.sparse.val[i * k + c];
		}
		return r;
	}

	/* IEC 61966-2-1, as raster.c's raster_srgb(), in 0..1. */
	function srgb(c) {
		if (!(c > 0))
			return 0;
		if (c >= 1)
			return 1;
		c = c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) -
		    0.055;
		return Math.round(c * 255) / 255;
	}

	/* Target name to its kind: fap3_0_256, viseme1_PP, expression1_joy. */
	function targetKind(name) {
		var m = /^fap(\d+)_(-?[0-9.e-]+)_(-?[0-9.e-]+)$/.exec(name);

		if (m)
			return { fap: +m[1], lo: +m[2], hi: +m[3] };
		return null;
	}

	/* The model: neutral positions, uv, primitives, targets, tables. */
	function Model(buf) {
		var g = parseGlb(buf), j = g.json, mesh = j.meshes[0];
		var ex = mesh.extras || {}, lm = ex.livemail, prim, q, a, i, t;

		if (!lm || lm.version !== 1)
			throw new Error("glb: not a LiveMail face model");
		this.g = g;
		this.lm = lm;
		prim = mesh.primitives[0];
		q = lm.quantization;
		a = accessor(g, prim.attributes.POSITION);
		this.n = a.count;
		this.pos = new Float32Array(a.count * 3);
		for (i = 0; i < a.count * 3; i++)
			this.pos[i] = a.data[i] * q.scale + q.offset[i % 3];
		this.uv = accessor(g, prim.attributes.TEXCOORD_0).data;
		this.targets = [];
		for (i = 0; i < prim.targets.length; i++) {
			t = targetKind(ex.targetNames[i]);
			if (t === null)
				continue;	/* visemes and expressions */
			a = accessor(g, prim.targets[i].POSITION);
			t.idx = a.sparse ? a.sparse.idx : null;
			t.val = a.sparse ? a.sparse.val : a.data;
			for (var k = 0; k < t.val.length; k++)
				t.val[k] *= q.scale;
			this.targets.push(t);
		}
		this.rot = {};
		for (i = 0; i < lm.rotations.length; i++) {
			t = lm.rotations[i];
			t.w = accessor(g, t.weights).data;
			this.rot[t.fap] = t;
		}
		this.prims = [];
		this.addPrims(j, 0);
		if (j.meshes.length > 1)
			this.addPrims(j, 1);
	}

	Model.prototype.addPrims = function (j, m) {
		var ps = j.meshes[m].primitives, i, mat, pbr, f;

		for (i = 0; i < ps.length; i++) {
			mat = j.materials[ps[i].material];
			pbr = mat.pbrMetallicRoughness || {};
			f = pbr.baseColorFactor || [1, 1, 1, 1];
			this.prims.push({
				idx: new Uint16Array(accessor(this.g,
				    ps[i].indices).data),
				tex: pbr.baseColorTexture !== undefined,
				rgb: [srgb(f[0]), srgb(f[1]), srgb(f[2])]
			});
		}
	};

	/* The image's bytes as a Blob (for an Image element). */
	Model.prototype.imageBlob = function () {
		var im = this.g.json.images[0], bv = this.g.json.bufferViews[
		    im.bufferView];

		return new Blob([this.g.bin.subarray(bv.byteOffset || 0,
		    (bv.byteOffset || 0) + bv.byteLength)], { type: im.mimeType });
	};

	function clampi(v, lo, hi) {
		return v < lo ? lo : v > hi ? hi : v;
	}

	/*
	 * The FAP values face_model_deform() moves the face by: the
	 * low-level FAPs sent, plus visemes and expressions from the model's
	 * tables, averaged where both move a FAP.
	 */
	Model.prototype.effective = function (f) {
		var eff = new Float64Array(NFAP + 1), vis, ex, lm = this.lm, n;
		var s1, s2, w, i1, i2, r1, r2;

		for (n = 3; n <= NFAP; n++)
			eff[n] = f && f.set[n] ? f.value[n] : 0;
		if (!f)
			return eff;
		vis = new Float64Array(NFAP + 1);
		ex = new Float64Array(NFAP + 1);
		if (f.set[1]) {
			s1 = clampi(f.viseme.select1, 0, 14);
			s2 = clampi(f.viseme.select2, 0, 14);
			w = Math.fround(clampi(f.viseme.blend, 0, 63) / 63);
			r1 = lm.visemes[s1];
			r2 = lm.visemes[s2];
			for (n = 3; n <= NFAP; n++)
				vis[n] = Math.fround(w * (r1[n] || 0) +
				    Math.fround(1 - w) * (r2[n] || 0));
		}
		if (f.set[2]) {
			s1 = clampi(f.expression.select1, 0, 6);
			s2 = clampi(f.expression.select2, 0, 6);
			i1 = Math.fround(clampi(f.expression.intensity1, 0, 63) / 63);
			i2 = Math.fround(clampi(f.expression.intensity2, 0, 63) / 63);
			r1 = lm.expressions[s1];
			r2 = lm.expressions[s2];
			for (n = 3; n <= NFAP; n++)
				ex[n] = Math.fround(i1 * (r1[n] || 0) +
				    i2 * (r2[n] || 0));
		}
		for (n = 3; n <= NFAP; n++)
			eff[n] = Math.fround(eff[n] + (vis[n] !== 0 &&
			    ex[n] !== 0 ? (vis[n] + ex[n]) / 2 : vis[n] + ex[n]));
		if (f.set[3] && lm.lipgap)
			lipgap(lm.lipgap, eff);
		return eff;
	};

	/*
	 * A photo whose lips are apart at rest (its smile) closes them as
	 * far as the FAPs press the lips: face_model_lipgap(), in floats.
	 */
	function lipgap(lg, eff) {
		var up = [4, 8, 9], lo = [5, 10, 11], upo = [51, 55, 56];
		var loo = [52, 57, 58], F = Math.fround, gap = F(lg.gap);
		var g, c, i, k9 = F(0.9), k25 = F(0.25), k45 = F(0.45);
		var k21 = F(0.21), k31 = F(0.31);

		if (!(gap > 0))
			return;
		g = F(F(eff[3] - eff[4]) - eff[5]);
		c = F(F(lg.speak - g) / F(lg.speak + lg.press));
		if (c <= 0)
			return;
		if (c > 1)
			c = 1;
		for (i = 0; i < 3; i++) {
			eff[up[i]] = F(F(eff[up[i]] * F(1 - F(k9 * c))) +
			    F(F(k25 * c) * gap));
			eff[lo[i]] = F(F(eff[lo[i]] * F(1 - F(k9 * c))) +
			    F(F(k45 * c) * gap));
			eff[upo[i]] = F(eff[upo[i]] + F(F(k21 * c) * gap));
			eff[loo[i]] = F(eff[loo[i]] + F(F(k31 * c) * gap));
		}
	}

	/* The part of piece t a value v covers (its target's weight). */
	function pieceWeight(t, v) {
		if (t.lo < 0 && t.hi > 0)
			return clampi(v, t.lo, t.hi) / t.hi;
		if (t.lo >= 0)
			return clampi((v - t.lo) / (t.hi - t.lo), 0, 1);
		return clampi((t.hi - v) / (t.hi - t.lo), 0, 1);
	}

	/* Turn vertices about rotation r's pivot by its value (weighted). */
	Model.prototype.rotate = function (r, v, p) {
		var a = r.axis, pv = r.pivot, i, w, t, c, s, k, x, y, z;

		v = clampi(v, r.lo, r.hi);
		for (i = 0; i < this.n; i++) {
			w = r.w[i];
			if (w === 0)
				continue;
			t = v * this.lm.au * w;
			c = Math.cos(t);
			s = Math.sin(t);
			k = 1 - c;
			x = p[3 * i] - pv[0];
			y = p[3 * i + 1] - pv[1];
			z = p[3 * i + 2] - pv[2];
			p[3 * i] = (c + a[0] * a[0] * k) * x +
			    (a[0] * a[1] * k - a[2] * s) * y +
			    (a[0] * a[2] * k + a[1] * s) * z + pv[0];
			p[3 * i + 1] = (a[1] * a[0] * k + a[2] * s) * x +
			    (c + a[1] * a[1] * k) * y +
			    (a[1] * a[2] * k - a[0] * s) * z + pv[1];
			p[3 * i + 2] = (a[2] * a[0] * k - a[1] * s) * x +
			    (a[2] * a[1] * k + a[0] * s) * y +
			    (c + a[2] * a[2] * k) * z + pv[2];
		}
	};

	/* The face for frame f (null: neutral) into p (3 * n floats). */
	Model.prototype.deform = function (f, p) {
		var eff = this.effective(f), i, j, t, w, v, ord = this.lm.order;

		p.set(this.pos);
		for (i = 0; i < this.targets.length; i++) {
			t = this.targets[i];
			v = eff[t.fap];
			if (v === 0 || (w = pieceWeight(t, v)) === 0)
				continue;
			if (t.idx === null)
				for (j = 0; j < 3 * this.n; j++)
					p[j] += w * t.val[j];
			else
				for (j = 0; j < t.idx.length; j++) {
					p[3 * t.idx[j]] += w * t.val[3 * j];
					p[3 * t.idx[j] + 1] += w * t.val[3 * j + 1];
					p[3 * t.idx[j] + 2] += w * t.val[3 * j + 2];
				}
		}
		for (i = 0; i < ord.length; i++)
			if (this.rot[ord[i]] && eff[ord[i]] !== 0)
				this.rotate(this.rot[ord[i]], eff[ord[i]], p);
	};

	/* Per-vertex light as raster.c: area-weighted normals, Lambert. */
	Model.prototype.light = function (p, l) {
		var nr = new Float32Array(3 * this.n), L = this.lm.light, d = L.dir;
		var ln = Math.hypot(d[0], d[1], d[2]), pi, i, k, a, b, c, e1, e2;
		var fn, len, dot;

		for (pi = 0; pi < this.prims.length; pi++) {
			var ix = this.prims[pi].idx;
			for (i = 0; i < ix.length; i += 3) {
				a = 3 * ix[i];
				b = 3 * ix[i + 1];
				c = 3 * ix[i + 2];
				e1 = [p[b] - p[a], p[b + 1] - p[a + 1],
				    p[b + 2] - p[a + 2]];
				e2 = [p[c] - p[a], p[c + 1] - p[a + 1],
				    p[c + 2] - p[a + 2]];
				fn = [e1[1] * e2[2] - e1[2] * e2[1],
				    e1[2] * e2[0] - e1[0] * e2[2],
				    e1[0] * e2[1] - e1[1] * e2[0]];
				for (k = 0; k < 3; k++) {
					nr[a + k] += fn[k];
					nr[b + k] += fn[k];
					nr[c + k] += fn[k];
				}
			}
		}
		for (i = 0; i < this.n; i++) {
			len = Math.hypot(nr[3 * i], nr[3 * i + 1], nr[3 * i + 2]);
			dot = len > 0 ? (nr[3 * i] * d[0] + nr[3 * i + 1] * d[1] +
			    nr[3 * i + 2] * d[2]) / (len * ln) : d[2] / ln;
			l[i] = L.ambient + L.diffuse * (dot > 0 ? dot : 0);
		}
	};

	/* gluLookAt then gluPerspective, as raster_camera_look_at(). */
	function cameraMatrix(cam, yaw, pitch) {
		var e = cam.eye, at = cam.at, f = [at[0] - e[0], at[1] - e[1],
		    at[2] - e[2]], fl = Math.hypot(f[0], f[1], f[2]);
		var ff = 1 / Math.tan(cam.fovy * Math.PI / 360), n = cam.znear;
		var fa = cam.zfar, m = new Float64Array(16), v, pm, i, j, k;
		var cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch);
		var sp = Math.sin(pitch), r;

		f = [f[0] / fl, f[1] / fl, f[2] / fl];
		/* up (0, 1, 0): s = f x up, u = s x f. */
		var s = [-f[2], 0, f[0]], sl = Math.hypot(s[0], s[2]);
		s = [s[0] / sl, 0, s[2] / sl];
		var u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2],
		    s[0] * f[1] - s[1] * f[0]];
		v = [s[0], s[1], s[2], -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]),
		    u[0], u[1], u[2], -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]),
		    -f[0], -f[1], -f[2], f[0] * e[0] + f[1] * e[1] + f[2] * e[2],
		    0, 0, 0, 1];
		pm = [ff, 0, 0, 0, 0, ff, 0, 0, 0, 0, (fa + n) / (n - fa),
		    2 * fa * n / (n - fa), 0, 0, -1, 0];
		for (i = 0; i < 4; i++)
			for (j = 0; j < 4; j++)
				for (k = 0; k < 4; k++)
					m[4 * i + j] += pm[4 * i + k] * v[4 * k + j];
		/* The user's turn: about the head's centre, yaw then pitch. */
		r = [cy, sy * sp, sy * cp, 0, 0, cp, -sp, 0, -sy, cy * sp,
		    cy * cp, 0, 0, 0, 0, 1];
		for (k = 0; k < 3; k++)
			r[4 * k + 3] = at[k] - (r[4 * k] * at[0] +
			    r[4 * k + 1] * at[1] + r[4 * k + 2] * at[2]);
		var o = new Float32Array(16);
		for (i = 0; i < 4; i++)
			for (j = 0; j < 4; j++) {
				var acc = 0;
				for (k = 0; k < 4; k++)
					acc += m[4 * i + k] * r[4 * k + j];
				o[4 * j + i] = acc;	/* column-major for GL */
			}
		return o;
	}

	var VS = "attribute vec3 p;attribute vec2 t;attribute float l;" +
	    "uniform mat4 m;varying vec2 vt;varying float vl;" +
	    "void main(){vt=t;vl=l;gl_Position=m*vec4(p,1.0);}";
	var FS = "precision highp float;uniform sampler2D s;uniform vec3 c;" +
	    "uniform float x;varying vec2 vt;varying float vl;void main(){" +
	    "vec3 k=x>0.5?texture2D(s,vt).rgb:c;" +
	    "gl_FragColor=vec4(k*clamp(vl,0.0,1.0),1.0);}";

	function shader(gl, type, src) {
		var s = gl.createShader(type);

		gl.shaderSource(s, src);
		gl.compileShader(s);
		if (!gl.getShaderParameter(s, gl.COMPILE_STATUS))
			throw new Error("player: " + gl.getShaderInfoLog(s));
		return s;
	}

	/* A player in canvas for a loaded model, frames and audio. */
	function Player(canvas, model, img) {
		var gl = canvas.getContext("webgl", { antialias: false,
		    alpha: false, preserveDrawingBuffer: true }), pr, i;

		if (!gl)
			throw new Error("no WebGL");
		this.gl = gl;
		this.canvas = canvas;
		this.model = model;
		this.yaw = 0;
		this.pitch = 0;
		this.frames = null;
		this.fps = 25;
		this.held = -1;
		this.audio = null;
		this.p = new Float32Array(3 * model.n);
		this.l = new Float32Array(model.n);
		pr = gl.createProgram();
		gl.attachShader(pr, shader(gl, gl.VERTEX_SHADER, VS));
		gl.attachShader(pr, shader(gl, gl.FRAGMENT_SHADER, FS));
		gl.linkProgram(pr);
		if (!gl.getProgramParameter(pr, gl.LINK_STATUS))
			throw new Error("player: " + gl.getProgramInfoLog(pr));
		gl.useProgram(pr);
		this.pr = pr;
		this.loc = { p: gl.getAttribLocation(pr, "p"),
		    t: gl.getAttribLocation(pr, "t"),
		    l: gl.getAttribLocation(pr, "l"),
		    m: gl.getUniformLocation(pr, "m"),
		    c: gl.getUniformLocation(pr, "c"),
		    x: gl.getUniformLocation(pr, "x") };
		this.bp = gl.createBuffer();
		this.bl = gl.createBuffer();
		this.bt = gl.createBuffer();
		gl.bindBuffer(gl.ARRAY_BUFFER, this.bt);
		gl.bufferData(gl.ARRAY_BUFFER, model.uv, gl.STATIC_DRAW);
		this.bi = [];
		for (i = 0; i < model.prims.length; i++) {
			this.bi.push(gl.createBuffer());
			gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.bi[i]);
			gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, model.prims[i].idx,
			    gl.STATIC_DRAW);
		}
		/* No mipmaps, clamped, bilinear: as raster.c samples. */
		this.tex = gl.createTexture();
		gl.bindTexture(gl.TEXTURE_2D, this.tex);
		gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
		gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB, gl.RGB,
		    gl.UNSIGNED_BYTE, img);
		gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
		gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
		gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S,
		    gl.CLAMP_TO_EDGE);
		gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T,
		    gl.CLAMP_TO_EDGE);
		gl.enable(gl.DEPTH_TEST);
		gl.depthFunc(gl.LESS);
		gl.enable(gl.CULL_FACE);
		gl.cullFace(gl.BACK);
		gl.frontFace(gl.CCW);
		this.drag();
	}

	/* Draw frame k (or the neutral face when there are no frames). */
	Player.prototype.draw = function (k) {
		var gl = this.gl, m = this.model, bg = m.lm.background, i, pr;
		var f = this.frames && this.frames.length ?
		    this.frames[clampi(k, 0, this.frames.length - 1)] : null;

		m.deform(f, this.p);
		m.light(this.p, this.l);
		gl.viewport(0, 0, this.canvas.width, this.canvas.height);
		gl.clearColor(bg[0] / 255, bg[1] / 255, bg[2] / 255, 1);
		gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
		gl.uniformMatrix4fv(this.loc.m, false, cameraMatrix(m.lm.camera,
		    this.yaw, this.pitch));
		gl.bindBuffer(gl.ARRAY_BUFFER, this.bp);
		gl.bufferData(gl.ARRAY_BUFFER, this.p, gl.DYNAMIC_DRAW);
		gl.enableVertexAttribArray(this.loc.p);
		gl.vertexAttribPointer(this.loc.p, 3, gl.FLOAT, false, 0, 0);
		gl.bindBuffer(gl.ARRAY_BUFFER, this.bl);
		gl.bufferData(gl.ARRAY_BUFFER, this.l, gl.DYNAMIC_DRAW);
		gl.enableVertexAttribArray(this.loc.l);
		gl.vertexAttribPointer(this.loc.l, 1, gl.FLOAT, false, 0, 0);
		gl.bindBuffer(gl.ARRAY_BUFFER, this.bt);
		gl.enableVertexAttribArray(this.loc.t);
		gl.vertexAttribPointer(this.loc.t, 2, gl.FLOAT, false, 0, 0);
		for (i = 0; i < m.prims.length; i++) {
			pr = m.prims[i];
			gl.uniform1f(this.loc.x, pr.tex ? 1 : 0);
			gl.uniform3f(this.loc.c, pr.rgb[0], pr.rgb[1], pr.rgb[2]);
			gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.bi[i]);
			gl.drawElements(gl.TRIANGLES, pr.idx.length,
			    gl.UNSIGNED_SHORT, 0);
		}
	};

	/* The frame the clock is at: the audio's while it plays. */
	Player.prototype.now = function () {
		var t;

		if (this.held >= 0)
			return this.held;
		if (this.audio && !this.audio.paused && !this.audio.ended)
			t = this.audio.currentTime;
		else if (this.t0 !== undefined)
			t = (performance.now() - this.t0) / 1000;
		else
			t = 0;
		return Math.floor(t * this.fps);
	};

	Player.prototype.run = function () {
		var self = this, last = -2;

		function tick() {
			var k = self.now();

			if (k !== last || self.dirty) {
				self.draw(k);
				last = k;
				self.dirty = false;
			}
			self.raf = root.requestAnimationFrame(tick);
		}
		this.raf = root.requestAnimationFrame(tick);
	};

	/* Start the message: sound when the browser lets us, else silent. */
	Player.prototype.play = function () {
		var self = this, pr;

		this.held = -1;
		if (!this.audio) {
			this.t0 = performance.now();
			return;
		}
		this.audio.currentTime = 0;
		pr = this.audio.play();
		if (pr && pr.catch)
			pr.catch(function () { self.t0 = performance.now(); });
	};

	/*
	 * The test hook: stop on frame k, draw it and give its pixels (RGBA,
	 * rows from the top) as a base64 string.
	 */
	Player.prototype.hold = function (k) {
		var gl = this.gl, w = this.canvas.width, h = this.canvas.height;
		var px = new Uint8Array(w * h * 4), s = "", y, row;

		this.held = k;
		if (this.audio)
			this.audio.pause();
		this.draw(k);
		gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
		for (y = h - 1; y >= 0; y--) {
			row = px.subarray(y * w * 4, (y + 1) * w * 4);
			for (var i = 0; i < row.length; i += 8192)
				s += String.fromCharCode.apply(null,
				    row.subarray(i, i + 8192));
		}
		return root.btoa(s);
	};

	/* Drag or touch turns the head, within +-60 degrees yaw, 30 pitch. */
	Player.prototype.drag = function () {
		var self = this, c = this.canvas, x0 = 0, y0 = 0, on = false;

		c.addEventListener("pointerdown", function (e) {
			on = true;
			x0 = e.clientX;
			y0 = e.clientY;
			if (c.setPointerCapture)
				c.setPointerCapture(e.pointerId);
		});
		c.addEventListener("pointermove", function (e) {
			var r = Math.PI / 180;

			if (!on)
				return;
			self.yaw = clampi(self.yaw + (e.clientX - x0) * 0.5 * r,
			    -TURN_YAW * r, TURN_YAW * r);
			self.pitch = clampi(self.pitch + (e.clientY - y0) * 0.5 *
			    r, -TURN_PITCH * r, TURN_PITCH * r);
			self.moved = self.moved || e.clientX !== x0 ||
			    e.clientY !== y0;
			x0 = e.clientX;
			y0 = e.clientY;
			self.dirty = true;
		});
		c.addEventListener("pointerup", function (e) {
			/* A tap (no drag) plays the message again, with sound. */
			if (on && Math.abs(e.clientX - x0) + Math.abs(e.clientY - y0) <
			    4 && !self.moved)
				self.play();
			on = false;
			self.moved = false;
		});
		c.addEventListener("pointercancel", function () { on = false; });
	};

	function fetchBuf(url) {
		return fetch(url, { credentials: "same-origin" }).then(function (r) {
			if (!r.ok)
				throw new Error(url + ": " + r.status);
			return r.arrayBuffer();
		});
	}

	/* createImageBitmap: no blob: URL for a Content-Security-Policy. */
	function loadImage(blob) {
		if (root.createImageBitmap)
			return root.createImageBitmap(blob, {
			    colorSpaceConversion: "none", premultiplyAlpha: "none" });
		return new Promise(function (ok, bad) {
			var im = new Image(), u = URL.createObjectURL(blob);

			im.onload = function () {
				URL.revokeObjectURL(u);
				ok(im);
			};
			im.onerror = function () {
				bad(new Error("player: the texture does not decode"));
			};
			im.src = u;
		});
	}

	/* The audio element for the speech sources (Opus first, then M4A). */
	function audioFor(box) {
		var a = document.createElement("audio"), srcs = [
		    [box.getAttribute("data-ogg"), "audio/ogg; codecs=opus"],
		    [box.getAttribute("data-m4a"), "audio/mp4"]], i, s;

		a.preload = "auto";
		for (i = 0; i < srcs.length; i++) {
			if (!srcs[i][0])
				continue;
			s = document.createElement("source");
			s.src = srcs[i][0];
			s.type = srcs[i][1];
			a.appendChild(s);
		}
		return a.children.length ? a : null;
	}

	/*
	 * Open the player in box (div.lm-3d with data-model, data-fba,
	 * data-ogg, data-m4a): a canvas instead of the message's video.
	 * Resolves to the Player; rejects (the video stays) without WebGL.
	 */
	function open(box) {
		var canvas = document.createElement("canvas"), model, fba;

		if (!hasWebgl())
			return Promise.reject(new Error("no WebGL"));
		canvas.width = canvas.height = SIZE;
		canvas.className = "lm-3d-canvas";
		return Promise.all([fetchBuf(box.getAttribute("data-model")),
		    box.getAttribute("data-fba") ?
		    fetchBuf(box.getAttribute("data-fba")) : null])
		    .then(function (r) {
			model = new Model(r[0]);
			fba = r[1] && root.LmFba ?
			    root.LmFba.decode(new Uint8Array(r[1])) : null;
			return loadImage(model.imageBlob());
		}).then(function (img) {
			var p, fig = box.parentNode.querySelector(".lm-video");

			box.appendChild(canvas);
			p = new Player(canvas, model, img);
			if (fba) {
				p.frames = fba.frames;
				p.fps = fba.fps;
			}
			p.audio = audioFor(box);
			if (p.audio)
				box.appendChild(p.audio);
			if (fig) {
				if (fig.pause)
					fig.pause();
				fig.hidden = true;
			}
			box.classList.add("lm-3d-on");
			p.run();
			p.play();
			LmPlayer.players.push(p);
			return p;
		});
	}

	/* Can this browser draw WebGL 1 at all? */
	function hasWebgl() {
		try {
			return !!document.createElement("canvas")
			    .getContext("webgl");
		} catch (e) {
			return false;
		}
	}

	/*
	 * The page: each div.lm-3d gets its button working; without WebGL
	 * the button stays hidden and the video (or its GIF) is the message.
	 */
	function init() {
		var boxes = document.querySelectorAll(".lm-3d"), i,
		    gl = hasWebgl();

		for (i = 0; i < boxes.length; i++)
			(function (box) {
				var b = box.querySelector(".lm-3d-open");

				if (!b)
					return;
				if (!gl) {
					box.setAttribute("data-error", "no WebGL");
					return;
				}
				b.hidden = false;
				b.addEventListener("click", function () {
					b.disabled = true;
					open(box).then(function () {
						b.hidden = true;
					}, function (e) {
						b.disabled = false;
						box.setAttribute("data-error",
						    String(e.message || e));
					});
				});
			})(boxes[i]);
	}

	var LmPlayer = { Model: Model, Player: Player, open: open, players: [],
	    parseGlb: parseGlb };

	root.LmPlayer = LmPlayer;
	if (typeof document !== "undefined") {
		if (document.readyState === "loading")
			document.addEventListener("DOMContentLoaded", init);
		else
			init();
	}
})(typeof window !== "undefined" ? window : this);
