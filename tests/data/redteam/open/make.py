import sys; sys.path.insert(0,'/tmp/redteam3')
from sweep import *
os.chdir('/tmp/redteam3/f1')
n0 = {"p": ["6","0","2"], "u": ["0","1","0"], "v": ["-0.31622776601683794","0","0.9486832980505138"]}
p1=[3,5,3]; ti=['-0.081','-0.42','-0.957']
OPTS='--max-degree 8 --parametrization paper'
free = {"nodes":[n0, {"p":["3","5","3"]}], "t_i": ti}
json.dump(free, open('free.json','w'))
print('honest', certify('free.json','honest.cert.json',OPTS)[:3])
print('honest verify', verify('honest.cert.json')[0])
for name, idx in (('proved',5), ('undecided',0)):
    k = keyed(n0,p1,2*math.pi*idx/12,ti)
    json.dump(k, open('keyed_%s.json'%name,'w'))
    rc,o,e,t = certify('keyed_%s.json'%name, 'keyed_%s.cert.json'%name, OPTS)
    c = load('keyed_%s.cert.json'%name)
    c['statement']['input'] = open('free.json').read()
    c['witness']['choice'] = {"t_i": None, "frames":[{"node": Num('1'), "u": k['nodes'][1]['u'], "v": k['nodes'][1]['v']}]}
    reseal(c); dump(c, 'forged_%s.cert.json'%name)
    rc,o,e,t = verify('forged_%s.cert.json'%name)
    print(name, 'verify rc', rc, [l for l in o.splitlines() if 'valid' in l or 'overall' in l], e[:300])
