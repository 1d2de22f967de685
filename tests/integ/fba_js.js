// Node half of tests/integ/fba.sh: wml/fba.js against the C decoder.
//   node fba_js.js same FILE.fba FILE.fap   every frame as the C decoder's
//                                          .fap has it (livemail fap)
//   node fba_js.js refuse FILE.fba         decode() must throw
// Prints one line; exits 0 when the claim holds.
"use strict";
const fs = require("fs");
const path = require("path");
const LmFba = require(path.join(process.env.top_srcdir || "../..",
    "wml/fba.js"));

function parseFap(text) {
	const lines = text.split(/\r?\n/).filter((l) => l.trim() !== "" &&
	    !l.startsWith("#"));
	const h = lines[0].split(/\s+/);
	const out = { name: h[1], fps: Number(h[2]), nframes: Number(h[3]),
	    frames: [] };
	for (let i = 1; i + 1 < lines.length; i += 2) {
		let mask = lines[i].trim().split(/\s+/);
		if (mask.length === 1)
			mask = mask[0].split("");
		const vals = lines[i + 1].trim().split(/\s+/).map(Number);
		const f = { set: mask.map(Number), vals: vals.slice(1) };
		out.frames.push(f);
	}
	return out;
}

// The values a .fap data line carries for frame f of fba.js.
function fapValues(f) {
	const v = [];
	for (let j = 1; j <= 68; j++) {
		if (!f.set[j])
			continue;
		if (j === 1)
			v.push(f.viseme.select1, f.viseme.select2, f.viseme.blend,
			    f.viseme.def);
		else if (j === 2)
			v.push(f.expression.select1, f.expression.intensity1,
			    f.expression.select2, f.expression.intensity2,
			    f.expression.init_face, f.expression.def);
		else
			v.push(f.value[j]);
	}
	return v;
}

function same(fbaPath, fapPath) {
	const js = LmFba.decode(new Uint8Array(fs.readFileSync(fbaPath)));
	const c = parseFap(fs.readFileSync(fapPath, "utf8"));
	if (js.nframes !== c.nframes || js.frames.length !== c.frames.length)
		return `frames: js ${js.nframes}, C ${c.nframes}`;
	if (Math.abs(js.fps - c.fps) > 1e-9 || js.name !== c.name)
		return `header: js ${js.name} ${js.fps}, C ${c.name} ${c.fps}`;
	for (let i = 0; i < c.frames.length; i++) {
		const f = js.frames[i];
		for (let j = 1; j <= 68; j++)
			if (f.set[j] !== c.frames[i].set[j - 1])
				return `frame ${i}: FAP ${j} mask differs`;
		const a = fapValues(f).join(" "), b = c.frames[i].vals.join(" ");
		if (a !== b)
			return `frame ${i}: js "${a}" C "${b}"`;
	}
	return null;
}

const [mode, a, b] = process.argv.slice(2);
if (mode === "same") {
	const why = same(a, b);
	console.log(why === null ? "same" : why);
	process.exit(why === null ? 0 : 1);
} else if (mode === "refuse") {
	try {
		LmFba.decode(new Uint8Array(fs.readFileSync(a)));
		console.log("accepted");
		process.exit(1);
	} catch (e) {
		console.log(e.message);
		process.exit(0);
	}
} else {
	console.error("usage: node fba_js.js same FBA FAP | refuse FBA");
	process.exit(2);
}
