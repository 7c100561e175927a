# hhosim - top-level build. `make` builds build/libhhosim.a and build/hhosim;
# `make check` runs every test; `make run` runs the main job. See README.md.

BUILD    ?= build
CC       ?= cc
OPT      ?= -O2
CFLAGS   ?= $(OPT) -g
WARN     := -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes
# _POSIX_C_SOURCE: clock_gettime, sigwait, strdup-free POSIX calls in server/ under -std=c11
CPPFLAGS := -D_POSIX_C_SOURCE=200809L -Icore -Iserver -I$(BUILD)/gen
PKGS     := jansson libmicrohttpd

ifeq ($(SANITIZE),1)
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
endif

PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
ALL_CFLAGS = $(WARN) $(CFLAGS) $(SANFLAGS) $(CPPFLAGS)
LDLIBS     = -lm -lpthread

CORE_SRC   := $(wildcard core/*.c)
CORE_OBJ   := $(CORE_SRC:%.c=$(BUILD)/%.o) $(BUILD)/gen/cycle_data.o
SERVER_SRC := $(wildcard server/*.c)
SERVER_OBJ := $(SERVER_SRC:%.c=$(BUILD)/%.o)
# the OpenAPI contract, embedded in the daemon for GET /openapi.yaml
SERVER_OBJ += $(BUILD)/gen/openapi_yaml.o
# web dashboard (issue 9, docs/web.md): web/dist, embedded for GET / (rules further down)
WEB_DIST   := web/dist/index.html web/dist/app.js web/dist/app.css
SERVER_OBJ += $(BUILD)/gen/web_assets.o
# everything of server/ but the program's entry point, for the tests to link against
SERVER_LIB_OBJ := $(filter-out $(BUILD)/server/main.o,$(SERVER_OBJ))
UNIT_SRC   := $(wildcard tests/unit/test_*.c)
UNIT_BIN   := $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)
CYCLE_CSV  := $(wildcard data/cycles/*.csv)
BENCH_SRC  := $(wildcard bench/*.c)
BENCH_BIN  := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)

.PHONY: all check run deps clean san-check tests bench
all: $(BUILD)/libhhosim.a $(BUILD)/hhosim

$(BUILD)/gen/cycle_data.c: tools/gen_cycles.sh $(CYCLE_CSV)
	@mkdir -p $(@D)
	sh tools/gen_cycles.sh data/cycles > $@.tmp && mv $@.tmp $@

$(BUILD)/gen/cycle_data.o: $(BUILD)/gen/cycle_data.c
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/gen/openapi_yaml.c: tools/embed.sh api-spec/openapi.yaml
	@mkdir -p $(@D)
	sh tools/embed.sh hs_openapi_yaml api-spec/openapi.yaml > $@.tmp && mv $@.tmp $@

$(BUILD)/gen/openapi_yaml.o: $(BUILD)/gen/openapi_yaml.c
	$(CC) $(ALL_CFLAGS) -c $< -o $@

# --- web dashboard (issue 9, docs/web.md) ---------------------------------------------------
# web/dist is the committed output of `npm ci && npm run build` in web/ (the suite
# tests/suites/web.sh checks it is the build of web/src), so `make` needs neither node nor
# the network: it only embeds the three files, as it does the OpenAPI text.
$(BUILD)/gen/web_assets.c: tools/embed.sh $(WEB_DIST)
	@mkdir -p $(@D)
	{ sh tools/embed.sh hs_web_index_html web/dist/index.html && \
	  sh tools/embed.sh hs_web_app_js web/dist/app.js && \
	  sh tools/embed.sh hs_web_app_css web/dist/app.css; } > $@.tmp && mv $@.tmp $@

$(BUILD)/gen/web_assets.o: $(BUILD)/gen/web_assets.c
	$(CC) $(ALL_CFLAGS) -c $< -o $@
# --- end of the web dashboard block ---------------------------------------------------------

$(BUILD)/core/%.o: core/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/server/%.o: server/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/libhhosim.a: $(CORE_OBJ)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/hhosim: $(SERVER_OBJ) $(BUILD)/libhhosim.a
	$(CC) $(CFLAGS) $(SANFLAGS) -o $@ $^ $(PKG_LIBS) $(LDLIBS)

$(BUILD)/tests/%: tests/unit/%.c $(SERVER_LIB_OBJ) $(BUILD)/libhhosim.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -Itests -MMD -MP -o $@ $< $(SERVER_LIB_OBJ) \
	    $(BUILD)/libhhosim.a $(PKG_LIBS) -lcmocka $(LDLIBS)

tests: all $(UNIT_BIN)

$(BUILD)/bench/%: bench/%.c $(SERVER_LIB_OBJ) $(BUILD)/libhhosim.a
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -MMD -MP -o $@ $< $(SERVER_LIB_OBJ) \
	    $(BUILD)/libhhosim.a $(PKG_LIBS) $(LDLIBS)

# Speed figures (README "Performance"): every bench/*.c program, then bench/*.sh scripts.
bench: .deps-ok
	@sh tools/deps.sh ensure bench
	$(MAKE) all $(BENCH_BIN)
	sh bench/run.sh $(BUILD)

deps:
	sh tools/deps.sh install build test

# Installs missing packages first when run as root; otherwise says what to install.
.deps-ok:
	@sh tools/deps.sh ensure build test

check: .deps-ok
	$(MAKE) tests
	sh tests/run.sh $(BUILD)

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
san-check: .deps-ok
	$(MAKE) BUILD=build-san SANITIZE=1 OPT=-O1 check

# The main job: the paper's break-even table, then the daemon in the foreground on
# RUN_LISTEN (Ctrl-C stops it), with curl lines to try.
RUN_LISTEN ?= 127.0.0.1:8080
run: .deps-ok
	$(MAKE) all
	@echo '{}' | $(BUILD)/hhosim break-even --table
	@echo
	@echo "Try, from another terminal:"
	@echo "  curl -s http://$(RUN_LISTEN)/healthz"
	@echo "  curl -s -H 'Content-Type: application/json' -d '{\"cycle\": \"wltc\", \"output\": {\"time_series\": false}}' http://$(RUN_LISTEN)/v1/simulate"
	@echo "  the dashboard: http://$(RUN_LISTEN)/"
	$(BUILD)/hhosim serve --listen $(RUN_LISTEN)

clean:
	rm -rf build build-san build-clang

.PHONY: .deps-ok
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)

# --- packaging and scale-out (issue 8, docs/deploy.md) --------------------------------------
# docker-test: as root, build docker/Dockerfile with buildah (no Docker engine needed) and check
#   the daemon run from the image; caches a debootstrap tarball in build/docker-cache.
# deploy-test: `hhosim probe`, then three daemons behind Debian's haproxy with the settings of
#   docker/haproxy.cfg: 300 requests, one backend stopped mid-run, none lost.
# k8s-test: docker/k8s/*.yaml and docker/compose.yaml against their schemas (npm packages).
.PHONY: docker-test deploy-test k8s-test
docker-test: .deps-ok
	$(MAKE) all
	HHOSIM=$(BUILD)/hhosim sh tests/deploy/docker.sh

deploy-test: .deps-ok
	@sh tools/deps.sh ensure deploy
	$(MAKE) all
	HHOSIM=$(BUILD)/hhosim sh tests/deploy/probe.sh
	HHOSIM=$(BUILD)/hhosim sh tests/deploy/haproxy.sh

k8s-test:
	sh tests/deploy/manifests.sh
# --- end of the packaging block -------------------------------------------------------------
