#!/usr/bin/env python3
"""refresh.py - rewrite the parts of openapi.yaml that follow the model: the Vehicle schemas
(one property per field of the preset, unit from the name) and the vehicles and simulate
examples, from the built program, so the contract tests pass again after a model change.
Usage: python3 api-spec/refresh.py [build/hhosim]   (from the repository root)"""
import json
import subprocess
import sys

prog = sys.argv[1] if len(sys.argv) > 1 else 'build/hhosim'
run = lambda args, inp=None: subprocess.run([prog] + args, input=inp, capture_output=True,
                                            text=True, check=True).stdout.strip()
veh = json.loads(run(['vehicle', 'segment-b-diesel']))
units=[('_kgm2','kg m^2'),('_kg_m3','kg/m^3'),('_kg_s_pa','kg/(s Pa)'),('_kg_per_kg','kg CO2 per kg fuel'),('_kg_l','kg/l'),('_mj_kg','MJ/kg'),('_j_kgk','J/(kg K)'),
 ('_nm_s_per_rad','N m s/rad'),('_nm_per_rad','N m/rad'),('_nm_per_rpm','N m/rpm'),('_nm','N m'),('_rpm','rpm'),('_kg','kg'),('_m2','m^2'),('_mm','mm'),('_cm3','cm^3'),
 ('_s2_per_m2','s^2/m^2'),('_s_per_m_pa','s/(m Pa)'),('_s_per_m','s/m'),('_per_pa','1/Pa'),('_pa_s2_per_m2','Pa s^2/m^2'),('_pa_s_per_m','Pa s/m'),('_pa','Pa'),('_m','m'),('_s','s'),('_w','W'),('_k','K'),('_l','l')]
def unit(k):
    for suf,u in units:
        if k.endswith(suf): return u
    return 'dimensionless'
props=[]
for k,v in veh.items():
    if k=='name': continue
    if isinstance(v,list):
        props.append(f"        {k}:\n          type: array\n          description: '{k.replace('_',' ')}, {unit(k)} (preset segment-b-diesel: {json.dumps(v)}).'\n          items: {{type: number}}")
    elif isinstance(v,int) and k=='n_cyl':
        props.append(f"        {k}: {{type: integer, minimum: 1, description: 'Number of cylinders (preset: {v}).'}}")
    elif isinstance(v,str):
        props.append(f"        {k}: {{type: string, description: '{k.replace('_',' ')} (preset segment-b-diesel: {v}).'}}")
    else:
        props.append(f"        {k}: {{type: number, description: '{k.replace('_',' ')}, {unit(k)} (preset segment-b-diesel: {v}).'}}")
vehicle_schema="""    Vehicle:
      type: object
      description: |
        Every parameter of a vehicle, units in the names. The model checks each against its
        physical rule (a 400 names the field). Defaults: the preset's values.
      required: [name]
      additionalProperties: false
      properties:
        name: {type: string, description: 'Preset name, or "custom" when overridden.'}
"""+"\n".join(props)+"\n"
vehicle_over="""    VehicleOverrides:
      type: object
      description: A preset (default segment-b-diesel) with any Vehicle fields overridden.
      properties:
        preset: {type: string, default: segment-b-diesel, description: 'Name from GET /v1/vehicles.'}
"""+"\n".join(props)+"\n      additionalProperties: false\n"
p='api-spec/openapi.yaml'; s=open(p).read()
s=s[:s.index("    Vehicle:\n      type: object\n")]+vehicle_schema+vehicle_over
sim=run(['simulate'], '{"cycle":"nedc","output":{"time_series":false}}')
vehicles=run(['vehicles'])
lines=s.split('\n')
for i,l in enumerate(lines):
    st=l.strip()
    ind=l[:len(l)-len(l.lstrip())]
    if st.startswith('value: {"inputs":{"vehicle"'): lines[i]=ind+'value: '+sim
    if st.startswith('example: {"vehicles":'): lines[i]=ind+'example: '+vehicles
open(p,'w').write('\n'.join(lines))
print('api-spec/openapi.yaml refreshed from', prog)
