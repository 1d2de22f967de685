# Sourced by the tests that need npm packages of tests/package.json:
# node_modules_for PKG finds (or makes with npm ci) the node_modules that
# holds PKG and exports LM_NODE_DIR. Missing node or npm: skip, but fail
# in CI (missing() of lib.sh, which must come first).
node_modules_for() {
	command -v node >/dev/null 2>&1 || missing "node is not installed"
	LM_NODE_DIR=
	for d in "$top_srcdir/tests" "$top_builddir/tests"; do
		if [ -f "$d/node_modules/$1/package.json" ]; then
			LM_NODE_DIR=$d
			break
		fi
	done
	if [ -z "$LM_NODE_DIR" ]; then
		command -v npm >/dev/null 2>&1 ||
		    missing "npm is not installed"
		LM_NODE_DIR="$top_srcdir/tests"
		if ! [ -w "$LM_NODE_DIR" ]; then
			LM_NODE_DIR="$top_builddir/tests"
			mkdir -p "$LM_NODE_DIR" &&
			    cp "$top_srcdir/tests/package.json" \
			    "$top_srcdir/tests/package-lock.json" \
			    "$LM_NODE_DIR/"
		fi
		if ! (cd "$LM_NODE_DIR" && npm ci --no-audit --no-fund) \
		    >"npm-ci-$1.log" 2>&1; then
			sed 's/^/# /' "npm-ci-$1.log" | tail -20
			rm -f "npm-ci-$1.log"
			missing "npm ci for $1 failed"
		fi
		rm -f "npm-ci-$1.log"
	fi
	export LM_NODE_DIR
}
