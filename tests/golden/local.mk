# tests/golden/: pages and figures compared with .ref files.

check_PROGRAMS += tests/golden/wapd_pages
tests_golden_wapd_pages_SOURCES = tests/golden/wapd_pages.c
EXTRA_DIST += tests/golden/wapd_pages.def
TESTS += tests/golden/wapd.sh tests/integ/wapd_http.sh \
	tests/integ/wapd_kannel.sh
EXTRA_DIST += tests/golden/wapd.sh tests/golden/wapd tests/golden/wapd.py \
	tests/integ/wapd_http.sh tests/integ/wapd_http.py \
	tests/integ/wapd_kannel.sh
