#!/usr/bin/env bash
# Installs viscodea into a temporary prefix and uses it from outside the
# build tree: builds examples/api/*.c with pkg-config (shared) and with a
# separate CMake project (shared and static), runs them and checks their
# output; then runs the Python binding's tests from the installed package.
#
# usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
here="$src/tests/install"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/viscodea-install.XXXXXX")
[ -n "${VISCODEA_KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
# Nothing from the build tree may leak into what is tested below.
unset VISCODEA_LIBRARY LD_LIBRARY_PATH PYTHONPATH PKG_CONFIG_PATH

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"

fail() { echo "test_install: $*" >&2; exit 1; }

pc=$(find "$prefix" -name viscodea.pc)
[ -n "$pc" ] || fail "no viscodea.pc installed"
libdir=$(dirname "$(dirname "$pc")")
for f in "$prefix/include/viscodea/viscodea.h" "$prefix/include/viscodea/schema.h" \
         "$prefix/include/viscodea/version.h" "$libdir/libviscodea.a" "$libdir/libviscodea.so" \
         "$libdir/cmake/viscodea/viscodeaConfig.cmake"; do
  [ -e "$f" ] || fail "not installed: $f"
done
# The version of CMakeLists.txt in the generated header, and the soname:
# libviscodea.so.MAJOR.MINOR while MAJOR is 0 (a minor version may break
# the ABI), libviscodea.so.MAJOR after.
version=$(sed -n 's/^project(viscodea VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
IFS=. read -r major minor patch <<<"$version"
grep -q "^#define VSC_VERSION_STRING \"$version\"" "$prefix/include/viscodea/version.h" \
  || fail "version.h does not carry $version"
want_soname=libviscodea.so.$major
[ "$major" = 0 ] && want_soname=libviscodea.so.$major.$minor
soname=$(readelf -d "$libdir/libviscodea.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
[ "$soname" = "$want_soname" ] || fail "soname '$soname', expected $want_soname"
grep -q "^_SONAME = \"$want_soname\"" "$src/python/viscodea/_core.py" \
  || fail "the Python binding does not load $want_soname"
[ -e "$libdir/$soname" ] || fail "no $libdir/$soname"
# Only the public vsc_ API is exported.
extra=$(nm -D --defined-only "$libdir/libviscodea.so" | awk '{print $3}' | grep -v '^vsc_' || true)
[ -z "$extra" ] || fail "symbols exported beyond vsc_*: $extra"
# ...and each of them is declared in the installed header, and vice versa.
exported=$(nm -D --defined-only "$libdir/libviscodea.so" | awk '{print $3}' | sort)
declared=$(sed -n 's/^VSC_API[^(]*[ *]\(vsc_[A-Za-z0-9_]*\)(.*/\1/p' "$prefix"/include/viscodea/*.h | sort)
[ "$exported" = "$declared" ] || fail "exported and declared functions differ: $(diff <(echo "$exported") <(echo "$declared") | grep '^[<>]' | tr '\n' ' ')"
# Man pages of the CLI, when docs/ has them.
for m in "$src"/docs/*.1; do
  [ -e "$m" ] || continue
  [ -e "$prefix/share/man/man1/$(basename "$m")" ] || fail "man page $(basename "$m") not installed"
done

export PKG_CONFIG_PATH="$libdir/pkgconfig"
[ "$(pkg-config --modversion viscodea)" = "$(sed -n 's/^project(viscodea VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")" ] \
  || fail "pkg-config --modversion disagrees with CMakeLists.txt"

run_check() { # NAME EXE...: run the example(s), check the output
  local name=$1; shift
  : >"$tmp/out.txt"
  if [ "$name" = first_cycle ]; then
    "$@" >>"$tmp/out.txt" && "$@" grease >>"$tmp/out.txt"
  else
    "$@" >>"$tmp/out.txt"
  fi || fail "$* failed"
  /usr/bin/python3 "$here/check_examples.py" "$name" "$tmp/out.txt" || fail "$* printed wrong values"
}

n=0
for c in "$src"/examples/api/*.c; do
  name=$(basename "$c" .c)
  # pkg-config, shared library, found at run time through LD_LIBRARY_PATH.
  cc -std=c11 -Wall -Wextra -Wpedantic -Werror -pthread $(pkg-config --cflags viscodea) \
     "$c" -o "$tmp/$name.pc" $(pkg-config --libs viscodea) || fail "pkg-config build of $name"
  LD_LIBRARY_PATH="$libdir" run_check "$name" "$tmp/$name.pc"
  deps=$(LD_LIBRARY_PATH="$libdir" ldd "$tmp/$name.pc")
  case "$deps" in *"$soname => $libdir/$soname"*) ;;
    *) fail "$name.pc does not load the installed library: $deps" ;; esac
  # pkg-config --static, linked against libviscodea.a.
  cc -std=c11 -Wall -Wextra -Werror -pthread $(pkg-config --cflags viscodea) "$c" -o "$tmp/$name.pcs" \
     $(pkg-config --static --libs viscodea | sed "s/-lviscodea/-Wl,-Bstatic -lviscodea -Wl,-Bdynamic/") \
     || fail "pkg-config --static build of $name"
  # (ldd's output is captured first: grep -q would close the pipe early
  # and pipefail would then see ldd die of SIGPIPE.)
  deps=$(ldd "$tmp/$name.pcs")
  case "$deps" in *libviscodea*) fail "$name.pcs is not static in viscodea" ;; esac
  run_check "$name" "$tmp/$name.pcs"
  n=$((n + 1))
done
[ "$n" -gt 0 ] || fail "no examples/api/*.c"

# A separate CMake project: find_package(viscodea), both targets.
cmake -S "$here/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DEXAMPLES_DIR="$src/examples/api" >"$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "CMake consumer configure"; }
cmake --build "$tmp/consumer" -j2 >>"$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "CMake consumer build"; }
for c in "$src"/examples/api/*.c; do
  name=$(basename "$c" .c)
  run_check "$name" "$tmp/consumer/${name}_shared"
  run_check "$name" "$tmp/consumer/${name}_static"
  deps=$(ldd "$tmp/consumer/${name}_shared")
  case "$deps" in *"$libdir/$soname"*) ;; *) fail "${name}_shared does not load the installed library" ;; esac
  deps=$(ldd "$tmp/consumer/${name}_static")
  case "$deps" in *libviscodea*) fail "${name}_static is not static in viscodea" ;; esac
done

# Python: the installed package, from outside the source tree.
pydir=$(dirname "$(find "$prefix" -path '*/viscodea/__init__.py')")
pydir=$(dirname "$pydir")
cli_bin=""; [ -x "$prefix/bin/viscodea" ] && cli_bin="$prefix/bin/viscodea"
( cd "$tmp" && PYTHONPATH="$pydir" VISCODEA_EXPECT_PREFIX="$prefix" PYTHONDONTWRITEBYTECODE=1 \
    VISCODEA_BIN="$cli_bin" VISCODEA_EXAMPLES="$src/examples" \
    /usr/bin/python3 -m pytest -q -p no:cacheprovider "$src/python/tests" ) || fail "Python tests from the installed prefix"
# Debian's python3 finds the package cmake --install put in the prefix
# (/usr/local: lib/python3.X/dist-packages, on its sys.path).
pyver=$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')
[ "$pydir" = "$prefix/lib/python$pyver/dist-packages" ] || fail "the package is in $pydir, not where python3 looks"
/usr/bin/python3 -c "import site, sys; p = site.getsitepackages(['$prefix']); sys.exit('$pydir' not in p)" \
  || fail "$pydir is not a site directory of python3 for the prefix $prefix"

# pip install ./python (a copy, no index, no network) into a venv, against
# the installed library: found by the dynamic loader (LD_LIBRARY_PATH) or
# VISCODEA_LIBRARY; nothing of the build or source tree on the path.
pipnote=""
if /usr/bin/python3 -m pip --version >/dev/null 2>&1 && /usr/bin/python3 -c "import venv, setuptools, wheel" 2>/dev/null; then
  mkdir "$tmp/pysrc"
  cp -r "$src/python/pyproject.toml" "$src/python/viscodea" "$tmp/pysrc/"
  /usr/bin/python3 -m venv --system-site-packages "$tmp/venv"
  "$tmp/venv/bin/python" -m pip install --no-index --no-build-isolation --no-cache-dir "$tmp/pysrc" \
    >"$tmp/pip.log" 2>&1 || fail "pip install ./python: $(tail -5 "$tmp/pip.log")"
  check='import os, sys, viscodea
venv, libdir = sys.argv[1], sys.argv[2]
assert viscodea.__file__.startswith(venv), viscodea.__file__
assert os.path.realpath(viscodea.library_path()).startswith(os.path.realpath(libdir)), viscodea.library_path()
r = viscodea.run(sys.argv[3], history=False, set={"voltage.cycles": 2})
print(repr(r.first_max_strain))'
  a=$(cd "$tmp" && LD_LIBRARY_PATH="$libdir" "$tmp/venv/bin/python" -c "$check" "$tmp/venv" "$libdir" \
      "$src/examples/paper-hydrogel.ini") || fail "the pip-installed package with LD_LIBRARY_PATH"
  b=$(cd "$tmp" && VISCODEA_LIBRARY="$libdir/$soname" "$tmp/venv/bin/python" -c "$check" "$tmp/venv" "$libdir" \
      "$src/examples/paper-hydrogel.ini") || fail "the pip-installed package with VISCODEA_LIBRARY"
  c=$(cd "$tmp" && PYTHONPATH="$pydir" /usr/bin/python3 -c "$check" "$pydir" "$libdir" \
      "$src/examples/paper-hydrogel.ini") || fail "the cmake-installed package"
  [ "$a" = "$b" ] && [ "$a" = "$c" ] || fail "pip and cmake installs differ: $a $b $c"
  pipnote=", pip install ./python"
else
  echo "test_install: python3-pip, python3-venv or python3-wheel missing: pip install ./python not tested" >&2
fi
echo "test_install: ok ($n examples, pkg-config shared + static, CMake shared + static, Python$pipnote)"
