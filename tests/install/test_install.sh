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
grep -q "^_SONAME = \"$want_soname\"" "$src/python/viscodea/__init__.py" \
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
echo "test_install: ok ($n examples, pkg-config shared + static, CMake shared + static, Python)"
