// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// The browser's part of web_look.sh: headless Chromium, driven by
// playwright-core, opens every HTML5 page of livemail-wapd at BASE at
// 360x740 and at 1280x800 and checks that wml/livemail.css shaped it:
// the gallery a grid of faces, the chosen face large, the message's face
// as wide as the card, buttons that look like buttons, nothing wider
// than the screen. Prints TAP lines numbered from TAP_START + 1 and
// writes the last number to TAP_COUNT; screenshots go to SHOTS. Exit 0
// when every check passed, 1 when one failed, 2 when the browser could
// not run at all.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import { done, launch, ok } from './chromium_lib.mjs';

const BASE = process.env.BASE;
const SHOTS = process.env.SHOTS;
const TOKEN = process.env.TOKEN;
const PAPER = 'rgb(255, 246, 239)';	// --bg of livemail.css
const HOT = 'rgb(228, 71, 90)';		// --hot: the buttons

const context = await launch(['--headless', '--disable-gpu',
	'--autoplay-policy=no-user-gesture-required'],
    { viewport: { width: 360, height: 740 }, deviceScaleFactor: 1 });
const page = context.pages()[0] || await context.newPage();
page.setDefaultTimeout(15000);
const problems = [];
page.on('pageerror', (e) => problems.push(`script: ${e}`));
page.on('console', (m) => {
	if (/Content Security Policy/i.test(m.text()))
		problems.push(`CSP: ${m.text()}`);
});
page.on('response', (r) => {
	// The error page is one on purpose; the favicon wapd has none of.
	if (r.status() >= 400 && !r.url().endsWith('/favicon.ico') &&
	    !r.url().endsWith('/no-such-page'))
		problems.push(`${r.status()} ${r.url()}`);
});
page.on('request', (r) => {
	if (!r.url().startsWith(BASE) && !r.url().startsWith('data:'))
		problems.push(`offsite: ${r.url()}`);
});

try {
	await stylesheet();
	await ready();
	for (const vp of [{ width: 360, height: 740 }, { width: 1280, height: 800 }])
		await walk(vp);
	ok(problems.length === 0, 'no script error, nothing blocked by the CSP, ' +
	    'no failed or offsite request', problems.join('\n'));
} catch (e) {
	ok(false, 'the walk through went on to its end', `${e.stack || e}\nat ${page.url()}`);
	try {
		await page.screenshot({ path: join(SHOTS, 'failure.png'), fullPage: true });
	} catch {
		// nothing more to show
	}
}
await context.close();
done();

// The stylesheet as wapd serves it: its type, its ETag, a 304.
async function stylesheet() {
	const r = await context.request.get(`${BASE}/livemail.css`);
	const body = await r.body();
	const etag = r.headers().etag || '';
	const file = readFileSync(process.env.CSS);
	ok(r.status() === 200 && r.headers()['content-type'] === 'text/css; charset=utf-8' &&
	    /^"[0-9a-f]{32}"$/.test(etag) && body.equals(file),
	    `/livemail.css is the file, text/css, ETag ${etag} (${body.length} bytes)`,
	    JSON.stringify(r.headers()));
	ok(body.length < 16384, `the stylesheet is small: ${body.length} bytes`);
	const again = await context.request.get(`${BASE}/livemail.css`,
	    { headers: { 'If-None-Match': etag } });
	ok(again.status() === 304 && (again.headers().etag || '') === etag,
	    `If-None-Match with its ETag: ${again.status()}`);
}

// The message rendered (its GIF there), before its page is looked at.
async function ready() {
	const t0 = Date.now();
	let st = 0;
	while (Date.now() - t0 < 40000) {
		st = (await context.request.get(`${BASE}/m/${TOKEN}.gif`)).status();
		if (st === 200)
			break;
		await new Promise((res) => setTimeout(res, 250));
	}
	ok(st === 200, `the message is rendered in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// Open a page, wait for its pictures, check the common look, keep a
// screenshot; returns the page's own measurements from probe().
async function look(vp, name, path, probe, sel) {
	const r = await page.goto(`${BASE}${path}`, { waitUntil: 'load' });
	if (sel)
		await page.waitForSelector(sel);
	await page.evaluate(() => Promise.all([...document.images].map((i) =>
	    i.complete ? 0 : new Promise((res) => { i.onload = i.onerror = res; }))));
	const v = await page.evaluate(() => {
		const b = getComputedStyle(document.body);
		return { bg: b.backgroundColor, sw: document.documentElement.scrollWidth,
		    iw: window.innerWidth, inline: document.querySelectorAll('style,[style]').length,
		    broken: [...document.images].filter((i) => !i.naturalWidth).length };
	});
	ok(v.bg === PAPER && v.inline === 0 && v.broken === 0 && v.sw <= v.iw,
	    `${vp.width}: ${name} (${r.status()}) is styled, fits (${v.sw} <= ${v.iw} px), ` +
	    'no broken picture', JSON.stringify(v));
	const out = probe ? await page.evaluate(probe) : null;
	await page.screenshot({ path: join(SHOTS, `${name}-${vp.width}.png`), fullPage: true });
	return out;
}

// The look of a button: the accent colour, rounded, big enough to touch.
function buttonLook() {
	const b = document.querySelector('main button[type=submit]');
	if (!b)
		return null;
	const s = getComputedStyle(b), r = b.getBoundingClientRect();
	return { bg: s.backgroundColor, radius: parseFloat(s.borderTopLeftRadius),
	    h: r.height, w: r.width };
}

async function walk(vp) {
	const small = vp.width < 500;
	await page.setViewportSize(vp);
	await context.clearCookies();
	await look(vp, 'home-anon', '/');
	const si = await look(vp, 'signin', '/signin', buttonLook);
	ok(si && si.bg === HOT && si.radius >= 16 && si.h >= 40,
	    `${vp.width}: the sign-in button looks like a button`, JSON.stringify(si));
	await look(vp, 'signup', '/signup');
	await look(vp, 'error', '/no-such-page');
	// A recipient, not signed in, opens the link of the SMS.
	await look(vp, 'message-anon', `/m/${TOKEN}`);

	// Sign in with the phone number and PIN.
	await page.goto(`${BASE}/signin`);
	const f = page.locator('form', { has: page.locator('input[name=n]') });
	await f.locator('input[name=n]').fill('+385911234567');
	await f.locator('input[name=pin]').fill('4321');
	await Promise.all([page.waitForURL(`${BASE}/`), f.locator('button').click()]);

	await look(vp, 'home', '/');
	const g = await look(vp, 'gallery', '/c', () => {
		const ul = document.querySelector('ul.lm-gallery');
		const img = document.querySelector('ul.lm-gallery img');
		return ul && img && { display: getComputedStyle(ul).display,
		    cols: getComputedStyle(ul).gridTemplateColumns.split(' ').length,
		    faces: ul.querySelectorAll('li').length,
		    names: [...ul.querySelectorAll('.lm-name')].map((e) => e.textContent),
		    w: img.getBoundingClientRect().width };
	});
	ok(g && g.display === 'grid' && g.faces === 4 && g.cols >= (small ? 2 : 4) &&
	    g.w >= (small ? 140 : 150) && g.names.includes('Grace'),
	    `${vp.width}: the gallery is a grid of ${g && g.faces} faces in ` +
	    `${g && g.cols} columns, ${g && Math.round(g.w)} px wide`, JSON.stringify(g));
	const c = await look(vp, 'compose', '/compose?c=1', () => {
		const img = document.querySelector('.lm-chosen img');
		const form = document.querySelector('form.lm-compose');
		return img && form && { w: img.getBoundingClientRect().width,
		    display: getComputedStyle(form).display };
	});
	ok(c && c.w >= (small ? 240 : 280) && (small || c.display === 'grid'),
	    `${vp.width}: compose shows the face ${c && Math.round(c.w)} px wide` +
	    (small ? '' : ', beside the form'), JSON.stringify(c));
	const m = await look(vp, 'message', `/m/${TOKEN}`, async () => {
		const v = document.querySelector('.lm-message figure video');
		if (v && v.readyState < 2)
			await new Promise((res) => {
				v.addEventListener('loadeddata', res);
				setTimeout(res, 5000);
			});
		const face = v || document.querySelector('.lm-message figure img');
		const card = document.querySelector('article.lm-message');
		const reply = document.querySelector('.lm-actions a.lm-reply');
		return face && card && { w: face.getBoundingClientRect().width,
		    card: card.getBoundingClientRect().width, tag: face.tagName,
		    reply: reply ? reply.getAttribute('href') : '',
		    share: [...document.querySelectorAll('.lm-share a')].map((e) =>
			e.getAttribute('href').replace(/[?].*/, '')).join(' ') };
	});
	ok(m && m.w > (small ? 300 : 400) && m.w >= m.card - 1,
	    `${vp.width}: the message's face (${m && m.tag}) fills its card: ` +
	    `${m && Math.round(m.w)} px`, JSON.stringify(m));
	ok(m && m.reply === `${BASE}/compose?c=2` && m.share === 'mailto: sms:',
	    `${vp.width}: the message has Reply (with Grace) and two share links`,
	    JSON.stringify(m));
	await look(vp, 'progress', `/p/${TOKEN}`);
	await look(vp, 'inbox', '/inbox');
	await look(vp, 'outbox', '/outbox');
	await look(vp, 'create', '/create');
	// The editor: upload the photo, then the mask page.
	await page.setInputFiles('input[name=photo]', process.env.PHOTO);
	await page.fill('input[name=name]', 'Eileen');
	await Promise.all([page.waitForURL(/\/create\/[a-z2-7]{26}$/),
	    page.click('button:has-text("Upload")')]);
	const draft = new URL(page.url()).pathname;
	await page.waitForSelector('#lm-mask[data-ready="1"]');
	const e = await look(vp, 'editor', draft, () => {
		const s = document.getElementById('lm-mask');
		return { w: s.getBoundingClientRect().width,
		    bg: getComputedStyle(s).backgroundColor };
	}, '#lm-mask[data-ready="1"]');
	ok(e.w >= vp.width * (small ? 0.85 : 0.5) && e.bg === 'rgb(34, 34, 34)',
	    `${vp.width}: the mask editor keeps its look from the stylesheet ` +
	    `(${Math.round(e.w)} px)`, JSON.stringify(e));
}
