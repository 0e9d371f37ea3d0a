# raycalc: see README.md.  make; make demo; make test; make install.
# Also: make check (sanitizers), make valgrind, make fuzz (clang).
.POSIX:
.SUFFIXES:

VERSION = 0.2.0
PREFIX = /usr/local
BINDIR = $(PREFIX)/bin
LIBDIR = $(PREFIX)/lib
INCLUDEDIR = $(PREFIX)/include
MANDIR = $(PREFIX)/share/man
PKGCONFIGDIR = $(LIBDIR)/pkgconfig
BASHCOMPDIR = $(PREFIX)/share/bash-completion/completions

CC = cc
CFLAGS = -O2 -g
WARN = -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
	-Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla
# Always on: C11, and no silent FMA contraction, so the last digit does not
# depend on the compiler or the CPU (an FMA is written as fma() on purpose).
RC_CFLAGS = -std=c11 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -Ilib $(WARN)
ALL_CFLAGS = $(RC_CFLAGS) $(CFLAGS)
AR = ar
ARFLAGS = rcs
LDLIBS = -lm

B = build
LIBH = lib/raycalc.h lib/internal.h lib/dd.h lib/numeric.h lib/bz.h lib/flat.h
LIBSRC = lib/status.c lib/bz.c lib/sphere.c lib/cylinder.c \
	lib/plane.c lib/triangle.c lib/box.c lib/barycentric.c lib/disk.c lib/quad.c
LIBOBJ = $(B)/lib/status.o $(B)/lib/bz.o $(B)/lib/sphere.o \
	$(B)/lib/cylinder.o $(B)/lib/plane.o $(B)/lib/triangle.o \
	$(B)/lib/box.o $(B)/lib/barycentric.o $(B)/lib/disk.o \
	$(B)/lib/quad.o $(LIBFMA)
# The FMA copies of the kernels (lib/internal.h, RC_DISPATCH): built with
# -mfma where the compiler targets x86-64 and can; otherwise empty.
LIBFMA = $(B)/lib/sphere_fma.o \
	$(B)/lib/cylinder_fma.o $(B)/lib/plane_fma.o $(B)/lib/triangle_fma.o \
	$(B)/lib/box_fma.o $(B)/lib/barycentric_fma.o $(B)/lib/quad_fma.o
# "yes" in $(B)/lib/fma.flags when the FMA copies are built.
FMA_ON = `test "$$(cat $(B)/lib/fma.flags)" = yes && echo -DRC_HAVE_FMA_CLONE`
CLIH = lib/raycalc.h cli/num.h cli/out.h cli/cli.h cli/exact.h cli/prim.h \
	cli/big.h cli/obj.h cli/xround.h cli/jw.h cli/ref.h cli/latex.h cli/scene.h \
	cli/bench.h
CLIOBJ = $(B)/cli/main.o $(B)/cli/parse.o $(B)/cli/options.o \
	$(B)/cli/num.o $(B)/cli/numfmt.o \
	$(B)/cli/out.o $(B)/cli/jw.o \
	$(B)/cli/show.o $(B)/cli/json.o $(B)/cli/batch.o $(B)/cli/scene.o \
	$(B)/cli/obj.o $(B)/cli/exact.o $(B)/cli/bench.o $(B)/cli/ref.o $(B)/cli/big.o \
	$(B)/cli/prim.o $(B)/cli/quad.o \
	$(B)/cli/diag.o $(B)/cli/svg.o $(B)/cli/xround.o $(B)/cli/typed.o \
	$(B)/cli/disk.o $(B)/cli/latex.o
TESTS = $(B)/test_num $(B)/test_table $(B)/test_lib $(B)/test_stiff \
	$(B)/test_need \
	$(B)/test_api $(B)/test_verdict $(B)/tgolden $(B)/example_sphere \
	$(B)/clone_dump $(B)/clone_dump_nofma $(B)/test_big $(B)/test_bigoom \
	$(B)/test_xround

all: $(B)/raycalc $(B)/libraycalc.a

$(B)/libraycalc.a: $(LIBOBJ)
	rm -f $@
	$(AR) $(ARFLAGS) $@ $(LIBOBJ)

$(B)/raycalc: $(CLIOBJ) $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLIOBJ) $(B)/libraycalc.a $(LDLIBS)

$(B)/lib/fma.flags:
	@mkdir -p $(B)/lib
	@if [ "$$(uname -m)" = x86_64 ] && printf '%s\n' \
	    'int main(void) { return !__builtin_cpu_supports("fma"); }' | \
	    $(CC) -mfma -x c -o /dev/null - >/dev/null 2>&1; \
	then echo yes; else echo no; fi > $@
$(B)/lib/status.o: lib/status.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/status.c
$(B)/lib/bz.o: lib/bz.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/bz.c
$(B)/lib/sphere.o: lib/sphere.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/sphere.c
$(B)/lib/cylinder.o: lib/cylinder.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/cylinder.c
$(B)/lib/plane.o: lib/plane.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/plane.c
$(B)/lib/triangle.o: lib/triangle.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/triangle.c
$(B)/lib/box.o: lib/box.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/box.c
$(B)/lib/barycentric.o: lib/barycentric.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/barycentric.c
$(B)/lib/disk.o: lib/disk.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/disk.c
$(B)/lib/quad.o: lib/quad.c $(LIBH) $(B)/lib/fma.flags
	$(CC) $(ALL_CFLAGS) $(FMA_ON) -c -o $@ lib/quad.c
$(B)/lib/quad_fma.o: lib/quad.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/quad.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/quad.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/sphere_fma.o: lib/sphere.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/sphere.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/sphere.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/cylinder_fma.o: lib/cylinder.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/cylinder.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/cylinder.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/plane_fma.o: lib/plane.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/plane.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/plane.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/triangle_fma.o: lib/triangle.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/triangle.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/triangle.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/box_fma.o: lib/box.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/box.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/box.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi
$(B)/lib/barycentric_fma.o: lib/barycentric.c $(LIBH) $(B)/lib/fma.flags
	@if [ "$$(cat $(B)/lib/fma.flags)" = yes ]; then \
	    echo "$(CC) ... -mfma -DRC_FMA_CLONE -c -o $@ lib/barycentric.c"; \
	    $(CC) $(ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c -o $@ lib/barycentric.c; \
	else printf 'typedef int rc_no_fma_copy;\n' | \
	    $(CC) $(ALL_CFLAGS) -x c -c -o $@ -; fi

$(B)/cli/main.o: cli/main.c cli/svg.h $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -DRC_VERSION_STRING='"$(VERSION)"' -c -o $@ cli/main.c
$(B)/cli/parse.o: cli/parse.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/parse.c
$(B)/cli/options.o: cli/options.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/options.c
$(B)/cli/diag.o: cli/diag.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/diag.c
$(B)/cli/batch.o: cli/batch.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/batch.c
$(B)/cli/scene.o: cli/scene.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/scene.c
$(B)/cli/obj.o: cli/obj.c cli/obj.h cli/num.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/obj.c
$(B)/cli/exact.o: cli/exact.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/exact.c
$(B)/cli/bench.o: cli/bench.c $(CLIH) cli/ref.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/bench.c
# The benchmark's and the stiff tests' reference: __float128 where the
# compiler has it (ref.c compiles to nothing useful elsewhere).
$(B)/cli/ref.o: cli/ref.c cli/ref.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/ref.c
$(B)/cli/num.o: cli/num.c cli/num.h cli/lemire_tables.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/num.c
$(B)/cli/numfmt.o: cli/numfmt.c cli/num.h cli/ryu_tables.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/numfmt.c
$(B)/cli/out.o: cli/out.c cli/out.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/out.c
$(B)/cli/quad.o: cli/quad.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/quad.c
$(B)/cli/prim.o: cli/prim.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/prim.c
$(B)/cli/show.o: cli/show.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/show.c
$(B)/cli/json.o: cli/json.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/json.c
$(B)/cli/svg.o: cli/svg.c cli/svg.h $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/svg.c
$(B)/cli/big.o: cli/big.c cli/big.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/big.c
$(B)/cli/xround.o: cli/xround.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/xround.c
$(B)/cli/typed.o: cli/typed.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/typed.c
$(B)/cli/jw.o: cli/jw.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/jw.c
$(B)/cli/disk.o: cli/disk.c cli/svg.h $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/disk.c
$(B)/cli/latex.o: cli/latex.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/latex.c

# Tests.  Test programs may use __float128 (gcc and clang on x86-64) for
# their independent reference; the library itself never does.
$(B)/test_num: tests/test_num.c tests/check.h cli/num.c cli/numfmt.c \
    cli/num.h cli/ryu_tables.h cli/lemire_tables.h
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_num.c cli/num.c cli/numfmt.c \
		$(LDLIBS)
# the table of primitives, linked with the command line but its main
TABLEOBJ = $(B)/cli/prim.o $(B)/cli/quad.o $(B)/cli/parse.o $(B)/cli/options.o \
	$(B)/cli/num.o $(B)/cli/numfmt.o \
	$(B)/cli/out.o $(B)/cli/jw.o \
	$(B)/cli/show.o $(B)/cli/json.o $(B)/cli/exact.o $(B)/cli/bench.o \
	$(B)/cli/ref.o $(B)/cli/diag.o $(B)/cli/big.o $(B)/cli/svg.o \
	$(B)/cli/xround.o $(B)/cli/typed.o $(B)/cli/disk.o $(B)/cli/latex.o
$(B)/test_table: tests/test_table.c tests/check.h $(TABLEOBJ) $(CLIH) \
    $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_table.c $(TABLEOBJ) \
	    $(B)/libraycalc.a $(LDLIBS)
$(B)/test_big: tests/test_big.c tests/check.h cli/big.h $(B)/cli/big.o
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_big.c $(B)/cli/big.o $(LDLIBS)
# The exact values' correct rounding against tests/xround_table.py's.
$(B)/test_xround: tests/test_xround.c tests/check.h tests/xround_cases.h \
    cli/xround.h cli/exact.h cli/big.h cli/num.h $(B)/cli/xround.o \
    $(B)/cli/big.o $(B)/cli/numfmt.o
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_xround.c $(B)/cli/xround.o \
		$(B)/cli/big.o $(B)/cli/numfmt.o $(LDLIBS)
# big.c again, with the allocator that fails on demand (BIG_TEST_ALLOC).
$(B)/test_bigoom: tests/test_bigoom.c tests/check.h cli/big.c cli/big.h
	$(CC) $(ALL_CFLAGS) -DBIG_TEST_ALLOC -Icli -o $@ tests/test_bigoom.c \
		cli/big.c $(LDLIBS)
$(B)/test_lib: tests/test_lib.c tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Ilib -o $@ tests/test_lib.c $(B)/libraycalc.a $(LDLIBS)
$(B)/test_stiff: tests/test_stiff.c cli/ref.c cli/ref.h tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_stiff.c cli/ref.c $(B)/libraycalc.a $(LDLIBS)
# The verdict sweep: the exact oracle tests/xv.c (none of lib/ but
# raycalc.h), the case generator tests/xvgen.c, and cli/ref.c as a second
# reference for the oracle itself.
XVSRC = tests/xv.c tests/xvgen.c
XVH = tests/xv.h tests/xvgen.h
# compiled once for the three programs that link them
XVOBJ = $(B)/tests/xv.o $(B)/tests/xvgen.o
$(B)/tests/xv.o: tests/xv.c $(XVH) lib/raycalc.h
	@mkdir -p $(B)/tests
	$(CC) $(ALL_CFLAGS) -c -o $@ tests/xv.c
$(B)/tests/xvgen.o: tests/xvgen.c $(XVH) lib/raycalc.h
	@mkdir -p $(B)/tests
	$(CC) $(ALL_CFLAGS) -c -o $@ tests/xvgen.c
$(B)/test_verdict: tests/test_verdict.c $(XVOBJ) $(XVH) cli/ref.c cli/ref.h \
    tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_verdict.c $(XVOBJ) cli/ref.c \
		$(B)/libraycalc.a $(LDLIBS)
# The FMA copies against the plain ones (tests/clone_dump.c): the same
# program linked with the library as built and with one built without
# the copies, whose outputs tests/run.sh compares.  Only the kernel files
# that have an FMA copy are compiled again; status.o and bz.o dispatch
# nothing and are the library's own.
NOFMA_SRC = lib/sphere.c lib/cylinder.c lib/plane.c lib/triangle.c \
	lib/box.c lib/barycentric.c lib/disk.c lib/quad.c
$(B)/nofma/libraycalc.a: $(NOFMA_SRC) $(LIBH) $(B)/lib/status.o $(B)/lib/bz.o
	@mkdir -p $(B)/nofma
	@rm -f $@ $(B)/nofma/*.o; for f in $(NOFMA_SRC); do \
		o=$(B)/nofma/$$(basename $$f .c).o; \
		echo "$(CC) ... -c -o $$o $$f"; \
		$(CC) $(ALL_CFLAGS) -c -o $$o $$f || exit 1; \
	done; $(AR) $(ARFLAGS) $@ $(B)/nofma/*.o $(B)/lib/status.o \
	    $(B)/lib/bz.o
$(B)/tests/clone_dump.o: tests/clone_dump.c $(XVH) lib/raycalc.h
	@mkdir -p $(B)/tests
	$(CC) $(ALL_CFLAGS) -c -o $@ tests/clone_dump.c
$(B)/clone_dump: $(B)/tests/clone_dump.o $(XVOBJ) $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -o $@ $(B)/tests/clone_dump.o $(XVOBJ) \
		$(B)/libraycalc.a $(LDLIBS)
$(B)/clone_dump_nofma: $(B)/tests/clone_dump.o $(XVOBJ) \
    $(B)/nofma/libraycalc.a
	$(CC) $(ALL_CFLAGS) -o $@ $(B)/tests/clone_dump.o $(XVOBJ) \
		$(B)/nofma/libraycalc.a $(LDLIBS)
$(B)/test_need: tests/test_need.c tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -o $@ tests/test_need.c $(B)/libraycalc.a $(LDLIBS)
$(B)/test_api: tests/test_api.c tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -o $@ tests/test_api.c $(B)/libraycalc.a $(LDLIBS)
$(B)/tgolden: tests/tgolden.c
	$(CC) $(ALL_CFLAGS) -o $@ tests/tgolden.c
$(B)/example_sphere: examples/sphere_only.c $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Ilib -o $@ examples/sphere_only.c $(B)/libraycalc.a $(LDLIBS)

test: all $(TESTS)
	@sh tests/run.sh $(B)

demo: $(B)/raycalc
	@sh examples/demo.sh $(B)

# make check: the whole suite again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (and LeakSanitizer, part of ASan on Linux)
# in $(CHECK_B), so that build/ is left alone.  The user's CFLAGS are
# kept and the sanitizer flags added.  A compiler without the sanitizer
# runtimes (libasan, libubsan) is a failure, not a skip: a check target
# that passes without checking would let CI pass without it.
# RAYCALC_TEST_MISSING="sanitizers" (or "valgrind" for make valgrind)
# acts as if they were missing, to test that.
CHECK_B = build-check
SAN_CFLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined \
	-fno-omit-frame-pointer -g
# The verdict sweep (tests/test_verdict.c) runs 1000000 cases in make
# test; under the sanitizers a tenth of that (RC_SWEEP_CASES overrides).
CHECK_SWEEP_CASES = 100000
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=99 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99 \
	RC_SWEEP_CASES=$${RC_SWEEP_CASES:-$(CHECK_SWEEP_CASES)}

check:
	@mkdir -p $(CHECK_B)
	@printf 'int main(void) { return 0; }\n' >$(CHECK_B)/probe.c
	@case " $${RAYCALC_TEST_MISSING:-} " in *" sanitizers "*) \
		echo "FAIL make check: RAYCALC_TEST_MISSING has sanitizers"; \
		exit 1 ;; esac; \
	if $(CC) $(SAN_CFLAGS) -o $(CHECK_B)/probe $(CHECK_B)/probe.c \
	    >/dev/null 2>&1 && $(CHECK_B)/probe; then \
		$(SAN_ENV) RC_CHECK_CFLAGS="$(SAN_CFLAGS)" $(MAKE) B=$(CHECK_B) \
		    CFLAGS="$(CFLAGS) $(SAN_CFLAGS)" test; \
	else \
		echo "FAIL make check: $(CC) cannot build and run a" \
		    "-fsanitize=address,undefined program (libasan/libubsan missing?)"; \
		exit 1; \
	fi

# (.POSIX makes the recipe shell run with -e: "|| st=$$?" keeps a
# command's failing status from ending the recipe.)
# make valgrind: the unit tests and some CLI runs of build/ under
# valgrind's memcheck; any memory error or leak fails (a failing check is
# make test's business, not this target's, but for test_xround: valgrind
# computes long double in double, and the correct roundings must not
# depend on that).  No valgrind is a failure.
VALGRIND = valgrind --quiet --error-exitcode=99 --leak-check=full \
	--errors-for-leak-kinds=definite,indirect
VG_RUNS = "sphere o=0,0,-5 d=0,0,1" "--json plane o=0,0,0 d=1,3,1 n=1,1,0 p=2,0,5" \
	"--brief triangle o=1,1,2 d=1,1,-2 A=0,0,0 B=4,0,0 C=0,4,0" \
	"--ascii box o=6,1,2 d=-2,1,1/2 min=0,0,0 max=4,4,4" \
	"--json cylinder o=0,0,5 d=1/4,0,-1 h=2" \
	"barycentric A=1,1 B=5,2 C=2,5 p=3,27/8" "sphere r=-1 o=0,0,0 d=1,0,0" \
	"--latex --standalone --exact sphere o=0,1/2,-5 d=0,0,1 r=5/2" \
	"--help" "--version"

# The README's pictures (examples/*.svg), rewritten by the README's own
# commands: every line "$ raycalc ... --svg=examples/F ..." of it, run
# from the top of the tree (a hit or a miss, status 0 or 1).  tests/run.sh checks that they still write
# what is committed.
pictures: $(B)/raycalc
	grep '^\$$ raycalc .*--svg=examples/' README.md | \
	    sed 's/^\$$ raycalc //' | while read -r args; do \
		$(B)/raycalc $$args >/dev/null; \
		[ $$? -le 1 ] || exit 1; \
	done

valgrind: all $(TESTS)
	@case " $${RAYCALC_TEST_MISSING:-} " in *" valgrind "*) \
		echo "FAIL make valgrind: RAYCALC_TEST_MISSING has valgrind"; \
		exit 1 ;; esac; \
	if ! command -v valgrind >/dev/null 2>&1; then \
		echo "FAIL make valgrind: valgrind not installed"; exit 1; \
	fi; \
	fail=0; \
	for t in test_num test_lib test_need test_api test_big test_bigoom; do \
		st=0; $(VALGRIND) --log-file=$(B)/valgrind.log $(B)/$$t \
		    >/dev/null </dev/null || st=$$?; \
		if [ $$st -ne 99 ] && [ ! -s $(B)/valgrind.log ]; then \
			echo "ok valgrind $$t"; \
		else \
			echo "FAIL valgrind $$t"; sed 's/^/#  /' $(B)/valgrind.log; \
			fail=1; \
		fi; \
	done; \
	st=0; $(VALGRIND) --log-file=$(B)/valgrind.log $(B)/test_xround \
	    >$(B)/valgrind.out </dev/null || st=$$?; \
	if [ $$st -eq 0 ] && [ ! -s $(B)/valgrind.log ]; then \
		echo "ok valgrind test_xround (and its roundings right there)"; \
	else \
		echo "FAIL valgrind test_xround: status $$st"; \
		grep '^FAIL' $(B)/valgrind.out | sed 's/^/#  /'; \
		sed 's/^/#  /' $(B)/valgrind.log; fail=1; \
	fi; \
	for a in $(VG_RUNS); do \
		st=0; $(VALGRIND) --log-file=$(B)/valgrind.log $(B)/raycalc $$a \
		    >/dev/null 2>&1 </dev/null || st=$$?; \
		if [ $$st -ne 99 ] && [ ! -s $(B)/valgrind.log ]; then \
			echo "ok valgrind raycalc $$a"; \
		else \
			echo "FAIL valgrind raycalc $$a"; \
			sed 's/^/#  /' $(B)/valgrind.log; fail=1; \
		fi; \
	done; \
	rm -f $(B)/valgrind.log; exit $$fail

# make fuzz: libFuzzer targets (tests/fuzz/fuzz_*.c), each run for
# FUZZ_SECONDS from its seed corpus (tests/fuzz/corpus/TARGET; what the
# fuzzer adds goes to $(FB)/corpus-TARGET), with the dictionary
# tests/fuzz/TARGET.dict where there is one, after replaying the saved
# crashes of tests/fuzz/regress/TARGET.  Needs clang; crashes are written
# to $(FB)/crash-*.  Exit status 1 if any target failed, 2 without clang.
FUZZCC = clang
FUZZ_SECONDS = 60
FUZZ_CFLAGS = -g -O1 -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=undefined
FUZZ_FLAGS = -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
FB = build-fuzz
FUZZ_TARGETS = num args line batch verdict obj scene exact
FUZZ_CLISRC = cli/parse.c cli/options.c cli/num.c cli/numfmt.c cli/out.c cli/jw.c \
	cli/show.c cli/json.c cli/exact.c cli/prim.c cli/quad.c cli/bench.c cli/ref.c \
	cli/diag.c cli/svg.c cli/big.c cli/obj.c cli/xround.c cli/typed.c \
	cli/disk.c cli/latex.c
FUZZ_ALL_CFLAGS = $(RC_CFLAGS) -Icli $(FUZZ_CFLAGS)
# The FMA copies of the kernels, as in the normal build: fuzzed too where
# the CPU runs them.  $(FB)/fma.flags holds -DRC_HAVE_FMA_CLONE or nothing.
FUZZ_FMA = `cat $(FB)/fma.flags` $(FB)/libfma.a

$(FB)/libfma.a: $(LIBSRC) $(LIBH)
	@mkdir -p $(FB)/lib
	@rm -f $@ $(FB)/lib/*.o; \
	if [ "$$(uname -m)" = x86_64 ] && printf '%s\n' \
	    'int main(void) { return !__builtin_cpu_supports("fma"); }' | \
	    $(FUZZCC) -mfma -x c -o /dev/null - >/dev/null 2>&1; then \
		for f in sphere cylinder plane triangle box barycentric quad; do \
			echo "$(FUZZCC) ... -mfma -DRC_FMA_CLONE -c -o $(FB)/lib/$${f}_fma.o lib/$$f.c"; \
			$(FUZZCC) $(FUZZ_ALL_CFLAGS) -mfma -DRC_FMA_CLONE -c \
			    -o $(FB)/lib/$${f}_fma.o lib/$$f.c || exit 1; \
		done; \
		echo -DRC_HAVE_FMA_CLONE >$(FB)/fma.flags; \
	else \
		printf 'typedef int rc_no_fma_copy;\n' | \
		    $(FUZZCC) -x c -c -o $(FB)/lib/none.o -; \
		: >$(FB)/fma.flags; \
	fi; \
	$(AR) $(ARFLAGS) $@ $(FB)/lib/*.o

$(FB)/fuzz_num: tests/fuzz/fuzz_num.c cli/num.c cli/numfmt.c cli/num.h \
    cli/lemire_tables.h
	@mkdir -p $(FB)
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_num.c cli/num.c \
		cli/numfmt.c $(LDLIBS)
$(FB)/fuzz_args: tests/fuzz/fuzz_args.c $(FUZZ_CLISRC) $(LIBSRC) $(CLIH) $(LIBH) \
    $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_args.c \
		$(FUZZ_CLISRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)
$(FB)/fuzz_line: tests/fuzz/fuzz_line.c $(FUZZ_CLISRC) $(LIBSRC) $(CLIH) $(LIBH) \
    $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_line.c \
		$(FUZZ_CLISRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)

$(FB)/fuzz_batch: tests/fuzz/fuzz_batch.c cli/batch.c $(FUZZ_CLISRC) $(LIBSRC) \
    $(CLIH) $(LIBH) $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_batch.c \
		$(FUZZ_CLISRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)

# The OBJ reader of scenes (obj.c), which does no I/O: lines fed to it.
$(FB)/fuzz_obj: tests/fuzz/fuzz_obj.c cli/obj.c cli/obj.h cli/num.c \
    cli/numfmt.c cli/num.h cli/lemire_tables.h
	@mkdir -p $(FB)
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_obj.c cli/obj.c \
		cli/num.c cli/numfmt.c $(LDLIBS)

# The scene reader and its tree (scene.c through scene.h), which reads
# its files through the fuzzer (tests/fuzz/fuzz_scene.c): no file opened.
$(FB)/fuzz_scene: tests/fuzz/fuzz_scene.c cli/scene.c cli/batch.c \
    $(FUZZ_CLISRC) $(LIBSRC) $(CLIH) $(LIBH) $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -o $@ tests/fuzz/fuzz_scene.c cli/scene.c \
		cli/batch.c $(FUZZ_CLISRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)

# The verdicts against the exact oracle of the sweep (tests/xv.c, xvgen.c).
$(FB)/fuzz_verdict: tests/fuzz/fuzz_verdict.c $(XVSRC) $(XVH) $(LIBSRC) \
    $(LIBH) $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -Itests -o $@ tests/fuzz/fuzz_verdict.c \
		$(XVSRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)

# The exact engine against the library, on the generator's doubles
# written exactly (tests/fuzz/fuzz_exact.c).
$(FB)/fuzz_exact: tests/fuzz/fuzz_exact.c $(XVSRC) $(XVH) $(FUZZ_CLISRC) \
    $(LIBSRC) $(CLIH) $(LIBH) $(FB)/libfma.a
	$(FUZZCC) $(FUZZ_ALL_CFLAGS) -Itests -o $@ tests/fuzz/fuzz_exact.c \
		$(XVSRC) $(FUZZ_CLISRC) $(LIBSRC) $(FUZZ_FMA) $(LDLIBS)

fuzz:
	@if ! command -v $(FUZZCC) >/dev/null 2>&1; then \
		echo "make fuzz: $(FUZZCC) not found: the libFuzzer targets" \
		    "need clang with -fsanitize=fuzzer (or set FUZZCC)" >&2; \
		exit 2; \
	fi
	@$(MAKE) FUZZCC=$(FUZZCC) $(FB)/fuzz_num $(FB)/fuzz_args $(FB)/fuzz_line \
	    $(FB)/fuzz_batch $(FB)/fuzz_verdict $(FB)/fuzz_obj $(FB)/fuzz_scene \
	    $(FB)/fuzz_exact
	@fail=0; \
	for t in $(FUZZ_TARGETS); do \
		set -- tests/fuzz/regress/$$t/*; \
		if [ -f "$$1" ]; then \
			if $(FB)/fuzz_$$t "$$@" >$(FB)/regress-$$t.log 2>&1; then \
				echo "ok fuzz-regress-$$t $$# saved inputs"; \
			else \
				echo "FAIL fuzz-regress-$$t: see $(FB)/regress-$$t.log"; \
				grep -e '^==.*ERROR' -e 'runtime error' -e '^Running:' \
				    $(FB)/regress-$$t.log | tail -n 4 | sed 's/^/#  /'; \
				fail=1; \
			fi; \
		fi; \
		mkdir -p $(FB)/corpus-$$t; \
		echo "# fuzz_$$t: $(FUZZ_SECONDS) s"; \
		case $$t in batch) maxlen=300000 ;; *) maxlen=4096 ;; esac; \
		dict=; if [ -f tests/fuzz/$$t.dict ]; then \
			dict=-dict=tests/fuzz/$$t.dict; fi; \
		if $(FB)/fuzz_$$t $(FUZZ_FLAGS) $$dict -max_len=$$maxlen \
		    -max_total_time=$(FUZZ_SECONDS) \
		    -artifact_prefix=$(FB)/ $(FB)/corpus-$$t tests/fuzz/corpus/$$t \
		    >$(FB)/fuzz-$$t.log 2>&1; then \
			echo "ok fuzz-$$t $$(grep -h '^stat::number_of_executed_units' \
			    $(FB)/fuzz-$$t.log | sed 's/.*: *//') executions"; \
		else \
			echo "FAIL fuzz-$$t: see $(FB)/fuzz-$$t.log"; \
			grep -e '^==.*ERROR' -e 'runtime error' -e 'Test unit written' \
			    $(FB)/fuzz-$$t.log | sed 's/^/#  /'; \
			fail=1; \
		fi; \
	done; \
	exit $$fail

# pkg-config file, generated with the install paths and the version.
PC_SED = -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' \
	-e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' -e 's|@VERSION@|$(VERSION)|g'

$(B)/raycalc.pc: raycalc.pc.in Makefile
	@mkdir -p $(B)
	sed $(PC_SED) raycalc.pc.in >$@

# The .pc is made again at install time: PREFIX may differ from the build.
install: all
	mkdir -p $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR) \
		$(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man3 \
		$(DESTDIR)$(PKGCONFIGDIR) $(DESTDIR)$(BASHCOMPDIR)
	cp -f $(B)/raycalc $(DESTDIR)$(BINDIR)/raycalc
	chmod 755 $(DESTDIR)$(BINDIR)/raycalc
	cp -f $(B)/libraycalc.a $(DESTDIR)$(LIBDIR)/libraycalc.a
	cp -f lib/raycalc.h $(DESTDIR)$(INCLUDEDIR)/raycalc.h
	cp -f man/raycalc.1 $(DESTDIR)$(MANDIR)/man1/raycalc.1
	cp -f man/raycalc.3 $(DESTDIR)$(MANDIR)/man3/raycalc.3
	sed $(PC_SED) raycalc.pc.in >$(DESTDIR)$(PKGCONFIGDIR)/raycalc.pc
	cp -f cli/raycalc.bash $(DESTDIR)$(BASHCOMPDIR)/raycalc
	cd $(DESTDIR)$(LIBDIR) && chmod 644 libraycalc.a
	cd $(DESTDIR)$(INCLUDEDIR) && chmod 644 raycalc.h
	chmod 644 $(DESTDIR)$(MANDIR)/man1/raycalc.1 \
		$(DESTDIR)$(MANDIR)/man3/raycalc.3 \
		$(DESTDIR)$(PKGCONFIGDIR)/raycalc.pc $(DESTDIR)$(BASHCOMPDIR)/raycalc

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/raycalc $(DESTDIR)$(LIBDIR)/libraycalc.a \
		$(DESTDIR)$(INCLUDEDIR)/raycalc.h $(DESTDIR)$(MANDIR)/man1/raycalc.1 \
		$(DESTDIR)$(MANDIR)/man3/raycalc.3 \
		$(DESTDIR)$(PKGCONFIGDIR)/raycalc.pc $(DESTDIR)$(BASHCOMPDIR)/raycalc

clean:
	rm -rf $(B) $(CHECK_B) $(FB) build-clang

.PHONY: all test demo check valgrind fuzz pictures install uninstall clean
