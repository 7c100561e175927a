/* http_h_health.c - /healthz, /livez, /readyz: constant-time answers for orchestrators. */
#include "hs_version.h"
#include "http_handlers.h"
#include "json_write.h"

static void health(http_reply *r, const char *status)
{
    jw w;
    jw_init(&w, &r->body);
    jw_object_begin(&w, NULL);
    jw_string(&w, "status", status);
    jw_string(&w, "version", HS_VERSION);
    jw_object_end(&w);
    buf_putc(&r->body, '\n');
    r->content_type = "application/json";
}

void http_h_healthz(const http_call *c, http_reply *r)
{
    (void)c;
    r->status = 200;
    health(r, "ok");
}

void http_h_livez(const http_call *c, http_reply *r)
{
    (void)c;
    r->status = 200;
    health(r, "ok");
}

/* Not ready once a shutdown began, so a load balancer stops sending before the port closes. */
void http_h_readyz(const http_call *c, http_reply *r)
{
    bool draining = atomic_load(&c->srv->draining);
    r->status = draining ? 503 : 200;
    health(r, draining ? "draining" : "ok");
}
