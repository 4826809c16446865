# Sourced by scripts/setup.sh and scripts/setup-bench.sh: the two idempotent installers they
# share. Set `tag` (the prefix of the messages) and `root` (the repository) before calling.

# install_debian_packages PKG...: apt-get installs the packages not yet installed; runs
# `apt-get update` only when one is missing.
install_debian_packages() {
  local missing=() p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]})); then
    echo "$tag: installing ${missing[*]}" >&2
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "$tag: all packages present" >&2
  fi
}

# npm_ci FOLDER WHAT [NPM FLAGS...]: npm packages pinned by FOLDER's package-lock.json,
# installed with `npm ci` only when node_modules was not installed from this very lock (a copy
# of the lock beside it is the stamp). Without node or npm it says what will be skipped.
npm_ci() {
  local name=$1 dir="$root/$1" what=$2
  shift 2
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "$tag: node or npm not found; $what will be skipped" >&2
    return
  fi
  local stamp="$dir/node_modules/.mrmesh-lock-installed"
  if [ -f "$stamp" ] && cmp -s "$stamp" "$dir/package-lock.json"; then
    echo "$tag: $name node_modules up to date" >&2
  else
    echo "$tag: npm ci in $name" >&2
    (cd "$dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci "$@" --no-audit --no-fund --loglevel=error >/dev/null)
    cp "$dir/package-lock.json" "$stamp"
  fi
}
