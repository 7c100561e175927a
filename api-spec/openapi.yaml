openapi: 3.1.0
info:
  title: hhosim
  version: 0.1.0
  summary: Vehicle driving-cycle simulation and on-board oxy-hydrogen (HHO) energy balance.
  description: |
    The HTTP/JSON interface of `hhosim serve`. Every answer is byte-identical to the
    command-line mode (`hhosim break-even`, `hhosim cycles`, ...) on the same request.
    Units are part of every field name (`_kw`, `_lpm`, `_pct`, ...). Errors are RFC 9457
    problem documents (`application/problem+json`) listing every invalid field by its JSON
    Pointer.
  license:
    name: see the repository
    identifier: MIT
# No authentication: the daemon listens on loopback by default; put it behind a proxy
# that authenticates when it must be reachable from elsewhere.
security: []
servers:
  - url: http://127.0.0.1:8080
    description: the default listen address of `hhosim serve`
tags:
  - name: health
    description: probes for orchestrators and monitoring
  - name: cycles
    description: the built-in driving cycles
  - name: energy
    description: the paper's energy balance (eqs 3-15)
paths:
  /healthz:
    get:
      tags: [health]
      operationId: healthz
      summary: Health and version
      responses:
        '200':
          description: The daemon is up.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
              example: {"status":"ok","version":"0.1.0"}
        '406': {$ref: '#/components/responses/NotAcceptable'}

  /livez:
    get:
      tags: [health]
      operationId: livez
      summary: Liveness probe
      responses:
        '200':
          description: The process answers.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
              example: {"status":"ok","version":"0.1.0"}
        '406': {$ref: '#/components/responses/NotAcceptable'}

  /readyz:
    get:
      tags: [health]
      operationId: readyz
      summary: Readiness probe (503 while draining at shutdown)
      responses:
        '200':
          description: Ready for traffic.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
              example: {"status":"ok","version":"0.1.0"}
        '503':
          description: A SIGTERM or SIGINT arrived; the daemon finishes the requests in flight and exits.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
              example: {"status":"draining","version":"0.1.0"}
        '406': {$ref: '#/components/responses/NotAcceptable'}

  /metrics:
    get:
      tags: [health]
      operationId: metrics
      summary: Prometheus counters
      description: |
        Prometheus text exposition format 0.0.4: `hhosim_http_requests_total{endpoint,status}`,
        `hhosim_http_request_duration_seconds` (histogram by endpoint),
        `hhosim_http_requests_in_flight`, `hhosim_simulations_total{endpoint}`,
        `hhosim_simulations_running`, `hhosim_simulations_waiting`,
        `hhosim_simulations_rejected_total`, `hhosim_simulation_slots`.
      responses:
        '200':
          description: The counters.
          content:
            text/plain:
              schema: {type: string}
              example: |
                # HELP hhosim_http_requests_in_flight Requests received and not yet answered.
                # TYPE hhosim_http_requests_in_flight gauge
                hhosim_http_requests_in_flight 1
        '406': {$ref: '#/components/responses/NotAcceptable'}

  /openapi.yaml:
    get:
      tags: [health]
      operationId: openapi
      summary: This contract, as built into the daemon
      responses:
        '200':
          description: The OpenAPI 3.1 document.
          content:
            application/yaml:
              schema: {type: string}
        '406': {$ref: '#/components/responses/NotAcceptable'}

  /v1/cycles:
    get:
      tags: [cycles]
      operationId: listCycles
      summary: Every built-in driving cycle with its statistics
      responses:
        '200':
          description: The cycle library.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/CycleList'}
              example: {"cycles":[{"name":"nedc","description":"NEDC: 4 x ECE-15 + EUDC, UNECE R83/R101, prescribed 5-speed gears","duration_s":1180,"distance_km":11.01319444,"v_max_kmh":120,"v_mean_kmh":33.59957627,"idle_share":0.2489415749,"has_gears":true,"points":1181},{"name":"wltc-class1","description":"WLTC class 1 (Low1 + Medium1 + Low1), UN GTR 15 Annex 1","duration_s":1611,"distance_km":11.42766667,"v_max_kmh":64.4,"v_mean_kmh":25.53668529,"idle_share":0.2171215881,"has_gears":false,"points":1612},{"name":"wltc-class2","description":"WLTC class 2 (Low2 + Medium2 + High2 + Extra High2), UN GTR 15 Annex 1","duration_s":1800,"distance_km":22.64913889,"v_max_kmh":123.1,"v_mean_kmh":45.29827778,"idle_share":0.1332593004,"has_gears":false,"points":1801},{"name":"wltc-class3a","description":"WLTC class 3a (v_max < 120 km/h), UN GTR 15 Annex 1","duration_s":1800,"distance_km":23.19358333,"v_max_kmh":131.3,"v_mean_kmh":46.38716667,"idle_share":0.130483065,"has_gears":false,"points":1801},{"name":"wltc-class3b","description":"WLTC class 3b (Low3 + Medium3b + High3b + Extra High3), UN GTR 15 Annex 1","duration_s":1800,"distance_km":23.26627778,"v_max_kmh":131.3,"v_mean_kmh":46.53255556,"idle_share":0.130483065,"has_gears":false,"points":1801},{"name":"udds","description":"US EPA UDDS (FTP-72, LA-4)","duration_s":1369,"distance_km":11.99023866,"v_max_kmh":91.2498048,"v_mean_kmh":31.53021122,"idle_share":0.1890510949,"has_gears":false,"points":1370},{"name":"ftp75","description":"US EPA FTP-75 (UDDS + first 505 s, no soak)","duration_s":1874,"distance_km":17.76943766,"v_max_kmh":91.2498048,"v_mean_kmh":34.13552593,"idle_share":0.1909333333,"has_gears":false,"points":1875},{"name":"hwfet","description":"US EPA HWFET (highway fuel economy test)","duration_s":765,"distance_km":16.50654966,"v_max_kmh":96.3997056,"v_mean_kmh":77.67788077,"idle_share":0.007832898172,"has_gears":false,"points":766},{"name":"us06","description":"US EPA US06 (SFTP aggressive driving)","duration_s":600,"distance_km":12.88758205,"v_max_kmh":129.2303232,"v_mean_kmh":77.32549229,"idle_share":0.07487520799,"has_gears":false,"points":601}],"aliases":[{"name":"wltc","cycle":"wltc-class3b"}]}
        '406': {$ref: '#/components/responses/NotAcceptable'}
  /v1/cycles/{name}:
    get:
      tags: [cycles]
      operationId: getCycle
      summary: One cycle's time and speed arrays (and gears when prescribed)
      parameters:
        - name: name
          in: path
          required: true
          description: A name from `GET /v1/cycles` or an alias (`wltc` = `wltc-class3b`).
          schema: {type: string, examples: [us06]}
        - name: format
          in: query
          required: false
          description: '`csv` answers `text/csv` (header row `t_s,v_kmh[,gear]`), overriding Accept.'
          schema: {type: string, enum: [json, csv], default: json}
      responses:
        '200':
          description: The cycle.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Cycle'}
              example: {"name":"us06","description":"US EPA US06 (SFTP aggressive driving)","t_s":[0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,40,41,42,43,44,45,46,47,48,49,50,51,52,53,54,55,56,57,58,59,60,61,62,63,64,65,66,67,68,69,70,71,72,73,74,75,76,77,78,79,80,81,82,83,84,85,86,87,88,89,90,91,92,93,94,95,96,97,98,99,100,101,102,103,104,105,106,107,108,109,110,111,112,113,114,115,116,117,118,119,120,121,122,123,124,125,126,127,128,129,130,131,132,133,134,135,136,137,138,139,140,141,142,143,144,145,146,147,148,149,150,151,152,153,154,155,156,157,158,159,160,161,162,163,164,165,166,167,168,169,170,171,172,173,174,175,176,177,178,179,180,181,182,183,184,185,186,187,188,189,190,191,192,193,194,195,196,197,198,199,200,201,202,203,204,205,206,207,208,209,210,211,212,213,214,215,216,217,218,219,220,221,222,223,224,225,226,227,228,229,230,231,232,233,234,235,236,237,238,239,240,241,242,243,244,245,246,247,248,249,250,251,252,253,254,255,256,257,258,259,260,261,262,263,264,265,266,267,268,269,270,271,272,273,274,275,276,277,278,279,280,281,282,283,284,285,286,287,288,289,290,291,292,293,294,295,296,297,298,299,300,301,302,303,304,305,306,307,308,309,310,311,312,313,314,315,316,317,318,319,320,321,322,323,324,325,326,327,328,329,330,331,332,333,334,335,336,337,338,339,340,341,342,343,344,345,346,347,348,349,350,351,352,353,354,355,356,357,358,359,360,361,362,363,364,365,366,367,368,369,370,371,372,373,374,375,376,377,378,379,380,381,382,383,384,385,386,387,388,389,390,391,392,393,394,395,396,397,398,399,400,401,402,403,404,405,406,407,408,409,410,411,412,413,414,415,416,417,418,419,420,421,422,423,424,425,426,427,428,429,430,431,432,433,434,435,436,437,438,439,440,441,442,443,444,445,446,447,448,449,450,451,452,453,454,455,456,457,458,459,460,461,462,463,464,465,466,467,468,469,470,471,472,473,474,475,476,477,478,479,480,481,482,483,484,485,486,487,488,489,490,491,492,493,494,495,496,497,498,499,500,501,502,503,504,505,506,507,508,509,510,511,512,513,514,515,516,517,518,519,520,521,522,523,524,525,526,527,528,529,530,531,532,533,534,535,536,537,538,539,540,541,542,543,544,545,546,547,548,549,550,551,552,553,554,555,556,557,558,559,560,561,562,563,564,565,566,567,568,569,570,571,572,573,574,575,576,577,578,579,580,581,582,583,584,585,586,587,588,589,590,591,592,593,594,595,596,597,598,599,600],"v_kmh":[0,0,0,0,0,0,0.3218688,1.1265408,1.7702784,2.7358848,9.656064,22.3698816,32.991552,41.3601408,40.2336,45.7053696,51.9818112,55.6833024,58.741056,61.7988096,64.2128256,67.9143168,70.4892672,71.1330048,69.8455296,68.5580544,64.8565632,63.0862848,61.7988096,61.7988096,63.0862848,62.4425472,62.4425472,58.741056,51.9818112,44.4178944,35.8883712,27.8416512,18.507456,9.3341952,1.9312128,0,0,0,0,0,0,0,0,1.2874752,14.8059648,23.9792256,29.2900608,35.7274368,43.7741568,50.5334016,54.3958272,59.8675968,65.6612352,70.811136,74.5126272,76.6047744,79.662528,82.3984128,85.295232,87.5483136,89.4795264,90.7670016,90.2841984,90.4451328,89.8013952,88.6748544,87.5483136,87.2264448,87.5483136,87.2264448,86.099904,84.1686912,83.685888,83.5249536,83.3640192,83.5249536,83.685888,84.49056,85.9389696,88.3529856,91.4107392,94.6294272,97.5262464,100.2621312,103.3198848,106.5385728,109.1135232,111.6884736,113.2978176,113.6196864,113.7806208,113.1368832,109.7572608,107.021376,104.4464256,102.5152128,100.584,98.169984,95.4340992,92.8591488,90.123264,87.709248,84.9733632,82.3984128,79.662528,77.248512,74.5126272,70.811136,66.1440384,62.4425472,60.6722688,58.9019904,56.8098432,48.28032,39.2679936,31.8650112,24.944832,17.3809152,10.1388672,5.1499008,3.3796224,1.9312128,0,0,0,0,0,0,0,0,4.3452288,14.8059648,25.9104384,36.5321088,46.9928448,55.0395648,62.4425472,69.201792,72.9032832,75.3172992,77.248512,79.662528,80.9500032,82.881216,84.0077568,84.6514944,85.295232,86.5827072,86.5827072,86.5827072,87.8701824,90.6060672,91.5716736,93.5028864,93.9856896,95.9169024,96.3997056,96.8825088,97.365312,96.0778368,93.8247552,93.5028864,93.0200832,92.2154112,92.53728,91.0888704,91.732608,91.0888704,90.927936,90.4451328,90.7670016,91.0888704,90.7670016,90.2841984,90.123264,89.9623296,88.1920512,87.2264448,87.8701824,84.0077568,88.0311168,89.6404608,91.732608,93.341952,93.5028864,95.5950336,96.3997056,98.169984,98.8137216,99.6183936,100.584,100.584,100.9058688,100.1011968,100.584,101.5496064,100.9058688,101.0668032,101.388672,103.1589504,102.8370816,103.1589504,103.4808192,103.802688,104.4464256,105.0901632,106.216704,106.216704,106.8604416,103.1589504,102.3542784,102.8370816,103.1589504,102.5152128,103.4808192,103.3198848,102.8370816,103.3198848,102.0324096,102.998016,102.8370816,102.998016,102.6761472,102.998016,101.8714752,102.0324096,102.8370816,102.998016,103.4808192,104.2854912,104.7682944,102.998016,103.3198848,101.5496064,102.5152128,101.5496064,102.5152128,102.193344,101.388672,101.5496064,101.388672,101.8714752,102.0324096,101.8714752,100.584,100.584,101.2277376,101.0668032,100.1011968,100.4230656,100.2621312,100.2621312,100.4230656,99.9402624,100.584,101.0668032,100.2621312,100.2621312,100.4230656,99.6183936,101.0668032,101.0668032,100.2621312,101.0668032,100.4230656,99.9402624,99.6183936,99.4574592,99.9402624,99.9402624,99.9402624,99.779328,100.4230656,100.1011968,100.1011968,100.4230656,100.9058688,100.7449344,102.5152128,103.4808192,104.2854912,104.7682944,106.0557696,106.3776384,107.826048,108.1479168,108.63072,109.9181952,109.9181952,110.7228672,111.2056704,111.6884736,115.3899648,116.0337024,120.5398656,116.8383744,116.1946368,116.1946368,115.872768,116.67744,117.1602432,116.9993088,115.5508992,114.9071616,114.4243584,114.4243584,114.1024896,114.263424,114.263424,114.5852928,116.0337024,116.8383744,118.4477184,120.3789312,121.8273408,124.4022912,126.1725696,127.6209792,125.8507008,122.310144,121.6664064,122.9538816,124.8850944,125.528832,127.2991104,127.942848,128.5865856,128.5865856,129.2303232,129.2303232,127.942848,127.942848,127.2991104,126.6553728,124.8850944,123.114816,119.5742592,116.8383744,113.9415552,108.7916544,106.8604416,107.3432448,106.3776384,106.0557696,106.5385728,106.3776384,107.9869824,108.4697856,109.9181952,109.9181952,110.5619328,109.7572608,109.5963264,109.435392,107.9869824,106.8604416,106.3776384,105.7339008,106.216704,106.8604416,106.216704,106.6995072,107.826048,108.63072,109.2744576,109.5963264,110.240064,110.8838016,110.4009984,111.6884736,111.6884736,111.6884736,112.65408,113.2978176,113.6196864,114.1024896,113.1368832,113.6196864,113.1368832,112.1712768,112.4931456,112.8150144,112.0103424,111.5275392,112.4931456,112.1712768,111.849408,112.4931456,112.9759488,112.9759488,112.9759488,114.263424,113.9415552,114.1024896,113.7806208,114.1024896,114.5852928,114.7462272,113.9415552,114.5852928,115.3899648,115.7118336,116.8383744,116.3555712,116.3555712,116.0337024,115.872768,115.7118336,116.8383744,117.1602432,117.8039808,116.0337024,115.068096,114.1024896,113.2978176,113.458752,114.1024896,112.9759488,114.263424,112.9759488,113.1368832,111.2056704,110.7228672,109.7572608,109.9181952,109.7572608,108.9525888,108.3088512,108.63072,108.7916544,108.7916544,108.1479168,107.826048,106.6995072,107.1823104,106.5385728,106.8604416,106.0557696,106.3776384,105.412032,100.1011968,100.1011968,98.8137216,98.3309184,98.8137216,98.3309184,98.8137216,98.8137216,99.4574592,99.4574592,99.4574592,99.4574592,100.1011968,99.4574592,100.1011968,100.7449344,100.1011968,100.7449344,100.1011968,100.7449344,100.7449344,101.388672,100.7449344,100.1011968,98.3309184,95.755968,94.6294272,91.4107392,89.6404608,87.0655104,82.881216,79.1797248,78.5359872,76.6047744,72.2595456,66.787776,59.8675968,55.6833024,53.108352,46.9928448,35.8883712,28.4853888,27.8416512,22.530816,16.09344,9.656064,3.218688,0,0,0,0,0,0,0,0,0.3218688,7.0811136,16.2543744,25.1057664,33.4743552,40.3945344,44.5788288,45.3835008,43.1304192,39.9117312,36.0493056,27.5197824,18.1855872,11.1044736,12.07008,17.8637184,24.7838976,32.0259456,38.9461248,43.6132224,45.866304,45.3835008,41.1992064,34.9227648,27.8416512,19.4730624,12.07008,9.3341952,3.8624256,1.9312128,3.0577536,10.7826048,18.9902592,27.0369792,34.9227648,41.6820096,44.5788288,45.061632,43.6132224,39.2679936,32.5087488,24.4620288,14.9668992,8.04672,4.6670976,3.8624256,13.5184896,21.726144,28.6463232,35.7274368,42.1648128,48.28032,47.9584512,41.842944,34.2790272,26.0713728,18.3465216,10.6216704,4.1842944,0,0,0,0,0,0,0,0,0.4828032,10.2998016,20.4386688,30.8994048,38.3023872,45.3835008,56.1661056,60.3504,64.8565632,72.42048,80.3062656,83.0421504,82.3984128,81.4328064,80.3062656,76.9266432,71.7767424,66.3049728,60.8332032,53.7520896,45.061632,38.1414528,30.2556672,20.7605376,9.9779328,3.5405568,0,0,0,0,0,0,0]}
            text/csv:
              schema: {type: string}
              example: "t_s,v_kmh\r\n0,0\r\n1,0\r\n"
        '400': {$ref: '#/components/responses/Invalid'}
        '404': {$ref: '#/components/responses/NotFound'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
  /v1/break-even:
    post:
      tags: [energy]
      operationId: breakEven
      summary: Break-even BTE gain curves (paper eqs 3-15, Fig. 5)
      description: |
        For each HHO flow, the brake-thermal-efficiency gain (%) the hydrogen must bring for
        the electrolysis to pay for itself, over a grid of engine power. Every field is
        optional; `{}` gives the paper's Fig. 5. Runs through the computation gate: at most
        `--threads` at once, the rest queued, 503 with Retry-After when the queue is full.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/BreakEvenRequest'}
            examples:
              small:
                summary: one flow on three powers
                value: {"hho_flows_lpm":[5],"power_kw":[1,10,50]}
              grid:
                summary: two flows, a power range, gamma from the gas state (eq 4)
                value: {"hho_flows_lpm":[1,5],"power_kw":{"from":5,"to":20,"step":5},"gas":{"pressure_pa":101325,"temperature_k":298.15}}
      responses:
        '200':
          description: The curves, with every input echoed (defaults filled in).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/BreakEvenAnswer'}
              examples:
                small:
                  summary: the answer to the request example "small"
                  value: {"inputs":{"eta_ice0":0.32,"hho_flows_lpm":[5],"reference_gain_pct":6,"eta_aux":1,"hhv_mj_kg":142,"lhv_mj_kg":120,"gamma_kg_s_per_lpm":9.24e-07,"power_kw":[1,10,50]},"curves":[{"flow_lpm":5,"h2_kg_s":0.00000462,"electrolyzer_power_kw":0.65604,"crossover_power_kw":7.799792,"power_kw":[1,10,50],"breakeven_gain_pct":[40.65132902,4.702887022,0.953879483]}]}
                grid:
                  summary: the answer to the request example "grid"
                  value: {"inputs":{"eta_ice0":0.32,"hho_flows_lpm":[1,5],"reference_gain_pct":6,"eta_aux":1,"hhv_mj_kg":142,"lhv_mj_kg":120,"gamma_kg_s_per_lpm":9.155785973e-07,"gas":{"pressure_pa":101325,"temperature_k":298.15,"molar_mass_g_mol":2.016},"power_kw":{"from":5,"to":20,"step":5}},"curves":[{"flow_lpm":1,"h2_kg_s":9.155785973e-07,"electrolyzer_power_kw":0.1300121608,"crossover_power_kw":1.545740827,"power_kw":[5,10,15,20],"breakeven_gain_pct":[1.883832415,0.9452162151,0.630880908,0.4734374526]},{"flow_lpm":5,"h2_kg_s":0.000004577892987,"electrolyzer_power_kw":0.6500608041,"crossover_power_kw":7.728704133,"power_kw":[5,10,15,20],"breakeven_gain_pct":[9.163231381,4.660765037,3.125172919,2.350687075]}]}
        '400': {$ref: '#/components/responses/Invalid'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '411': {$ref: '#/components/responses/LengthRequired'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/MediaType'}
        '503': {$ref: '#/components/responses/Overloaded'}
components:
  responses:
    Invalid:
      description: Malformed JSON (with line and column) or invalid values (every one listed).
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          examples:
            invalid:
              value: {"type":"https://hhosim.dev/problems/invalid-request","title":"The request has invalid values","status":400,"detail":"eta_ice0: must be a number, not a string (and 1 more)","errors":[{"field":"/eta_ice0","message":"must be a number, not a string"},{"field":"/hho_flows_lpm/1","message":"must be in (0, 1000]"}]}
            malformed:
              value: {"type":"https://hhosim.dev/problems/malformed-json","title":"The body is not valid JSON","status":400,"detail":"(body): invalid JSON at line 1, column 13: unexpected token near end of file","errors":[{"field":"","message":"invalid JSON at line 1, column 13: unexpected token near end of file"}]}
    NotFound:
      description: No such cycle (or path).
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          example: {"type":"https://hhosim.dev/problems/not-found","title":"No such resource","status":404,"detail":"(body): no cycle named 'xyz' (see the cycle list)","errors":[{"field":"","message":"no cycle named 'xyz' (see the cycle list)"}]}
    NotAcceptable:
      description: The Accept header excludes every representation of the resource.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    LengthRequired:
      description: A body without Content-Length (for example chunked).
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    TooLarge:
      description: The body is larger than `--max-body` (default 1 MiB); the connection is closed.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    MediaType:
      description: The body is not `application/json`.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Overloaded:
      description: Every computation slot is busy and the queue is full (or the wait exceeded 10 s).
      headers:
        Retry-After:
          description: Seconds to wait before retrying.
          schema: {type: integer, minimum: 1}
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
  schemas:
    Health:
      type: object
      required: [status, version]
      additionalProperties: false
      properties:
        status: {type: string, enum: [ok, draining]}
        version: {type: string, description: 'hhosim version (`hhosim version`).'}
    Problem:
      type: object
      description: RFC 9457 problem details; the same messages as the command line's stderr.
      required: [type, title, status]
      additionalProperties: false
      properties:
        type: {type: string, format: uri, description: URI naming the kind of problem.}
        title: {type: string, description: Short constant summary of the kind.}
        status: {type: integer, minimum: 400, maximum: 599, description: The HTTP status.}
        detail: {type: string, description: 'The first error as "field: message", and how many more.'}
        errors:
          type: array
          maxItems: 16
          items:
            type: object
            required: [field, message]
            additionalProperties: false
            properties:
              field: {type: string, description: 'JSON Pointer (RFC 6901) of the offending value; "" is the whole body.'}
              message: {type: string, description: The rule the value broke.}
    CycleList:
      type: object
      required: [cycles, aliases]
      additionalProperties: false
      properties:
        cycles:
          type: array
          items: {$ref: '#/components/schemas/CycleSummary'}
        aliases:
          type: array
          items:
            type: object
            required: [name, cycle]
            additionalProperties: false
            properties:
              name: {type: string, description: The alias.}
              cycle: {type: string, description: The cycle it names.}
    CycleSummary:
      type: object
      required: [name, description, duration_s, distance_km, v_max_kmh, v_mean_kmh, idle_share, has_gears, points]
      additionalProperties: false
      properties:
        name: {type: string}
        description: {type: string, description: Regulation and phases.}
        duration_s: {type: number, exclusiveMinimum: 0, description: 'Duration, s.'}
        distance_km: {type: number, minimum: 0, description: 'Distance of the speed trace, km.'}
        v_max_kmh: {type: number, minimum: 0, maximum: 500, description: 'Highest speed, km/h.'}
        v_mean_kmh: {type: number, minimum: 0, maximum: 500, description: 'Distance / duration, km/h.'}
        idle_share: {type: number, minimum: 0, maximum: 1, description: 'Share of points at standstill, 0-1.'}
        has_gears: {type: boolean, description: Whether the cycle prescribes gears.}
        points: {type: integer, minimum: 2, description: Number of points (1 Hz).}
    Cycle:
      type: object
      required: [name, description, t_s, v_kmh]
      additionalProperties: false
      properties:
        name: {type: string}
        description: {type: string}
        t_s:
          type: array
          minItems: 2
          description: 'Time, s, strictly increasing from >= 0.'
          items: {type: number, minimum: 0}
        v_kmh:
          type: array
          minItems: 2
          description: 'Target speed at each time, km/h, in [0, 500].'
          items: {type: number, minimum: 0, maximum: 500}
        gear:
          type: array
          description: 'Prescribed gear for each interval [t_i, t_i+1), 0 = neutral or clutch disengaged (only cycles with has_gears).'
          items: {type: integer, minimum: 0, maximum: 10}
    PowerRange:
      type: object
      additionalProperties: false
      description: 'An evenly spaced power grid from..to by step, kW; at most 100000 points.'
      properties:
        from: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 0.1, description: 'First power, kW, (0, 10000].'}
        to: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 50, description: 'Last power, kW, (0, 10000], >= from.'}
        step: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 0.1, description: 'Spacing, kW, (0, 10000].'}
    GasState:
      type: object
      additionalProperties: false
      required: [pressure_pa, temperature_k]
      description: The state of the gas the flow meter measures; gamma then follows from eq 4 (ideal gas).
      properties:
        pressure_pa: {type: number, minimum: 1000, maximum: 10000000, description: 'Pressure, Pa, [1e3, 1e7].'}
        temperature_k: {type: number, minimum: 150, maximum: 1000, description: 'Temperature, K, [150, 1000].'}
        molar_mass_g_mol: {type: number, minimum: 0.1, maximum: 100, default: 2.016, description: 'Molar mass of the metered gas, g/mol, [0.1, 100].'}
    HhoInputs:
      type: object
      description: The energy-balance constants; each optional, defaulting to the paper's value.
      properties:
        eta_ice0: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.32, description: 'Engine brake thermal efficiency without HHO, (0, 1].'}
        eta_aux: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1, description: 'Electrolyzer x generator x battery efficiency, (0, 1].'}
        hhv_mj_kg: {type: number, exclusiveMinimum: 0, maximum: 1000, default: 142, description: 'Higher heating value of H2, MJ/kg, (0, 1000].'}
        lhv_mj_kg: {type: number, exclusiveMinimum: 0, maximum: 1000, default: 120, description: 'Lower heating value of H2, MJ/kg, (0, 1000], <= hhv_mj_kg.'}
        gamma_kg_s_per_lpm: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 9.24e-7, description: 'H2 mass flow per HHO volume flow, (kg/s)/(l/min), (0, 1e-3]; not with gas.'}
        gas: {$ref: '#/components/schemas/GasState'}
        hho_flows_lpm:
          type: array
          minItems: 1
          maxItems: 16
          default: [1, 5, 30]
          description: 'HHO flows to evaluate, l/min, each in (0, 1000].'
          items: {type: number, exclusiveMinimum: 0, maximum: 1000}
        reference_gain_pct: {type: number, exclusiveMinimum: 0, maximum: 100, default: 6, description: 'The BTE gain whose crossover power is reported, %, (0, 100].'}
    BreakEvenRequest:
      allOf:
        - {$ref: '#/components/schemas/HhoInputs'}
      type: object
      unevaluatedProperties: false
      properties:
        power_kw:
          description: 'Engine power grid, kW: an array (1 to 100000 values, each in (0, 10000]) or a range; default {"from":0.1,"to":50,"step":0.1}.'
          oneOf:
            - type: array
              minItems: 1
              maxItems: 100000
              items: {type: number, exclusiveMinimum: 0, maximum: 10000}
            - {$ref: '#/components/schemas/PowerRange'}
    BreakEvenInputs:
      description: The request with every default filled in.
      allOf:
        - {$ref: '#/components/schemas/HhoInputs'}
      type: object
      required: [eta_ice0, hho_flows_lpm, reference_gain_pct, eta_aux, hhv_mj_kg, lhv_mj_kg, gamma_kg_s_per_lpm, power_kw]
      unevaluatedProperties: false
      properties:
        power_kw:
          oneOf:
            - type: array
              items: {type: number}
            - type: object
              required: [from, to, step]
              additionalProperties: false
              properties:
                from: {type: number}
                to: {type: number}
                step: {type: number}
    BreakEvenCurve:
      type: object
      required: [flow_lpm, h2_kg_s, electrolyzer_power_kw, crossover_power_kw, power_kw, breakeven_gain_pct]
      additionalProperties: false
      properties:
        flow_lpm: {type: number, exclusiveMinimum: 0, description: 'HHO flow, l/min.'}
        h2_kg_s: {type: number, exclusiveMinimum: 0, description: 'H2 mass flow, kg/s (eq 4).'}
        electrolyzer_power_kw: {type: number, exclusiveMinimum: 0, description: 'Electric power the electrolysis draws from the engine, kW.'}
        crossover_power_kw: {type: number, description: 'Engine power at which the break-even gain equals reference_gain_pct, kW.'}
        power_kw:
          type: array
          description: 'The power grid, kW.'
          items: {type: number}
        breakeven_gain_pct:
          type: array
          description: 'Break-even BTE gain at each power, % (eq 14); may exceed 100 at low power.'
          items: {type: number}
    BreakEvenAnswer:
      type: object
      required: [inputs, curves]
      additionalProperties: false
      properties:
        inputs: {$ref: '#/components/schemas/BreakEvenInputs'}
        curves:
          type: array
          description: One curve per flow, in request order.
          items: {$ref: '#/components/schemas/BreakEvenCurve'}
