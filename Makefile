# raycalc: see README.md.  make; make demo; make test; make install.
.POSIX:
.SUFFIXES:

VERSION = 0.1.0
PREFIX = /usr/local
BINDIR = $(PREFIX)/bin
LIBDIR = $(PREFIX)/lib
INCLUDEDIR = $(PREFIX)/include
MANDIR = $(PREFIX)/share/man

CC = cc
CFLAGS = -O2 -g
WARN = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
	-Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla
# Always on: C11, and no silent FMA contraction, so the last digit does not
# depend on the compiler or the CPU (an FMA is written as fma() on purpose).
RC_CFLAGS = -std=c11 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -Ilib $(WARN)
ALL_CFLAGS = $(RC_CFLAGS) $(CFLAGS)
AR = ar
ARFLAGS = rcs
LDLIBS = -lm

B = build
LIBH = lib/raycalc.h lib/internal.h lib/numeric.h
LIBOBJ = $(B)/lib/status.o $(B)/lib/numeric.o $(B)/lib/sphere.o \
	$(B)/lib/cylinder.o $(B)/lib/plane.o $(B)/lib/triangle.o \
	$(B)/lib/box.o $(B)/lib/barycentric.o
CLIH = lib/raycalc.h cli/num.h cli/out.h cli/cli.h cli/exact.h
CLIOBJ = $(B)/cli/main.o $(B)/cli/parse.o $(B)/cli/num.o $(B)/cli/out.o \
	$(B)/cli/show.o $(B)/cli/json.o $(B)/cli/batch.o $(B)/cli/scene.o \
	$(B)/cli/exact.o $(B)/cli/bench.o $(B)/cli/ref.o
TESTS = $(B)/test_num $(B)/test_lib $(B)/test_stiff $(B)/test_need \
	$(B)/tgolden $(B)/example_sphere

all: $(B)/raycalc $(B)/libraycalc.a

$(B)/libraycalc.a: $(LIBOBJ)
	rm -f $@
	$(AR) $(ARFLAGS) $@ $(LIBOBJ)

$(B)/raycalc: $(CLIOBJ) $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLIOBJ) $(B)/libraycalc.a $(LDLIBS)

$(B)/lib/status.o: lib/status.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/status.c
$(B)/lib/numeric.o: lib/numeric.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/numeric.c
$(B)/lib/sphere.o: lib/sphere.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/sphere.c
$(B)/lib/cylinder.o: lib/cylinder.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/cylinder.c
$(B)/lib/plane.o: lib/plane.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/plane.c
$(B)/lib/triangle.o: lib/triangle.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/triangle.c
$(B)/lib/box.o: lib/box.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/box.c
$(B)/lib/barycentric.o: lib/barycentric.c $(LIBH)
	@mkdir -p $(B)/lib
	$(CC) $(ALL_CFLAGS) -c -o $@ lib/barycentric.c

$(B)/cli/main.o: cli/main.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -DRC_VERSION_STRING='"$(VERSION)"' -c -o $@ cli/main.c
$(B)/cli/parse.o: cli/parse.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/parse.c
$(B)/cli/batch.o: cli/batch.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/batch.c
$(B)/cli/scene.o: cli/scene.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/scene.c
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
$(B)/cli/num.o: cli/num.c cli/num.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/num.c
$(B)/cli/out.o: cli/out.c cli/out.h
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/out.c
$(B)/cli/show.o: cli/show.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/show.c
$(B)/cli/json.o: cli/json.c $(CLIH)
	@mkdir -p $(B)/cli
	$(CC) $(ALL_CFLAGS) -c -o $@ cli/json.c

# Tests.  Test programs may use __float128 (gcc and clang on x86-64) for
# their independent reference; the library itself never does.
$(B)/test_num: tests/test_num.c tests/check.h cli/num.c cli/num.h
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_num.c cli/num.c $(LDLIBS)
$(B)/test_lib: tests/test_lib.c tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Ilib -o $@ tests/test_lib.c $(B)/libraycalc.a $(LDLIBS)
$(B)/test_stiff: tests/test_stiff.c cli/ref.c cli/ref.h tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Icli -o $@ tests/test_stiff.c cli/ref.c $(B)/libraycalc.a $(LDLIBS)
$(B)/test_need: tests/test_need.c tests/check.h $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -o $@ tests/test_need.c $(B)/libraycalc.a $(LDLIBS)
$(B)/tgolden: tests/tgolden.c
	$(CC) $(ALL_CFLAGS) -o $@ tests/tgolden.c
$(B)/example_sphere: examples/sphere_only.c $(B)/libraycalc.a
	$(CC) $(ALL_CFLAGS) -Ilib -o $@ examples/sphere_only.c $(B)/libraycalc.a $(LDLIBS)

test: all $(TESTS)
	@sh tests/run.sh $(B)

demo: $(B)/raycalc
	@sh examples/demo.sh $(B)

install: all
	mkdir -p $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR) \
		$(DESTDIR)$(MANDIR)/man1
	cp -f $(B)/raycalc $(DESTDIR)$(BINDIR)/raycalc
	cp -f $(B)/libraycalc.a $(DESTDIR)$(LIBDIR)/libraycalc.a
	cp -f lib/raycalc.h $(DESTDIR)$(INCLUDEDIR)/raycalc.h
	cp -f man/raycalc.1 $(DESTDIR)$(MANDIR)/man1/raycalc.1

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/raycalc $(DESTDIR)$(LIBDIR)/libraycalc.a \
		$(DESTDIR)$(INCLUDEDIR)/raycalc.h $(DESTDIR)$(MANDIR)/man1/raycalc.1

clean:
	rm -rf $(B)

.PHONY: all test demo install uninstall clean
