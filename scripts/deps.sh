# shellcheck shell=bash disable=SC2034  # the package lists are used by the scripts that source this
# Sourced by scripts/test.sh and scripts/demo.sh. Every dependency is a Debian 12 package; nothing is
# downloaded any other way. `arcsweep_require_packages PKG...` checks each package with `dpkg -s` and,
# only if some are missing, runs apt-get update + install for those (as root, or through sudo).

# What building the tool and running the demo needs.
ARCSWEEP_PACKAGES_DEMO=(
  build-essential cmake pkg-config
  libgmp-dev        # exact arithmetic
  libmpfr-dev       # areas rounded from their exact values
  libcli11-dev      # command line
  libpugixml-dev    # SVG XML (approx/)
  libglm-dev        # render math
  libpng-dev        # PNG output
  libosmesa6-dev    # headless OpenGL (llvmpipe)
  libegl-dev        # the EGL backend, for machines with a GPU
  libglu1-mesa-dev  # GLU tessellator, the triangulation peer
  librsvg2-bin      # rsvg-convert, the reference rasterizer the demo and the tests compare with
  python3-matplotlib  # arcsweep bench --plot (scripts/plot_bench_render.py, Debian's python3)
)
# What scripts/test.sh needs on top: the CGAL oracle and clang with libFuzzer.
ARCSWEEP_PACKAGES_TEST=(
  "${ARCSWEEP_PACKAGES_DEMO[@]}"
  catch2            # the tests
  libcgal-dev       # CGAL: the differential-test oracle and benchmark peer
  libgeos-dev libpolyclipping-dev  # GEOS and Clipper 6: bench_boolean's peers
  clang libclang-rt-14-dev
)

arcsweep_require_packages() {
  if ! command -v dpkg >/dev/null 2>&1; then
    echo "deps: no dpkg here (not Debian?); not checking packages: $*" >&2
    return 0
  fi
  local missing=() p
  for p in "$@"; do
    dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed' || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "deps: missing Debian packages: ${missing[*]}" >&2
      echo "deps: run as root or install sudo, or: apt-get install ${missing[*]}" >&2
      return 1
    fi
  fi
  echo "deps: installing ${missing[*]}"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}
