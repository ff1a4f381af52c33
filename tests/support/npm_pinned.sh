# Sourced by the npm-based tests: ensure_pinned_npm DIR NODE NPM LABEL makes DIR/node_modules hold exactly
# the devDependencies pinned in DIR/package.json, running `npm ci` only when they are missing. It fails
# (calls the caller's fail) rather than skipping when npm cannot install them.
installed_pinned() {  # installed_pinned DIR NODE
  "$2" -e '
    const fs = require("fs"), path = require("path");
    const dir = process.argv[1];
    const want = JSON.parse(fs.readFileSync(path.join(dir, "package.json"), "utf8")).devDependencies;
    for (const [name, version] of Object.entries(want)) {
      const p = path.join(dir, "node_modules", name, "package.json");
      if (!fs.existsSync(p) || JSON.parse(fs.readFileSync(p, "utf8")).version !== version) process.exit(1);
    }' "$1"
}
ensure_pinned_npm() {  # ensure_pinned_npm DIR NODE NPM LABEL
  local dir=$1 node=$2 npm=$3 label=$4
  installed_pinned "$dir" "$node" && return 0
  echo "$label: installing the pinned packages: npm ci in $dir"
  command -v "$npm" >/dev/null 2>&1 || fail "npm not found ('$npm') and $dir/node_modules lacks the pinned packages"
  (cd "$dir" && "$npm" ci --no-audit --no-fund) ||
    fail "'npm ci' failed in $dir (no access to the npm registry?). Run it once with network access; node_modules/ is reused afterwards."
  installed_pinned "$dir" "$node" || fail "npm ci did not install the versions pinned in $dir/package.json"
}
