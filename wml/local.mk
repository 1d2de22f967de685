# wml/: the XSLT stylesheets of the views (wml/README), installed under
# $(pkgdatadir)/wml where livemail-wapd(8) reads them.
wmldir = $(pkgdatadir)/wml
dist_wml_DATA = wml/wml11.xsl wml/xhtmlmp.xsl wml/html5.xsl \
	wml/editor.js wml/progress.js \
	wml/player.js wml/player.css wml/livemail.css
# The .fba decoder of the 3D player (livemail-fba(5)).
dist_wml_DATA += wml/fba.js
EXTRA_DIST += wml/README
