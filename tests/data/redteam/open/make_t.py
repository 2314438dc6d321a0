import sys; sys.path.insert(0,'/tmp/redteam3')
from sweep import *
os.chdir('/tmp/redteam3/f1')
n0 = {"p": ["6","0","2"], "u": ["0","1","0"], "v": ["-0.31622776601683794","0","0.9486832980505138"]}
p1=[3,5,3]; ti=['-0.081','-0.42','-0.957']
OPTS='--max-degree 8 --parametrization paper'
k = keyed(n0,p1,0.0,ti)
free = {"nodes":k['nodes']}
json.dump(free, open('free_t.json','w'))
rc,o,e,t = certify('free_t.json','honest_t.cert.json',OPTS); print('honest', rc, o.splitlines()[-1], verify('honest_t.cert.json')[0])
json.dump(k, open('keyed_t.json','w'))
rc,o,e,t = certify('keyed_t.json','keyed_t.cert.json',OPTS); print('keyed', rc)
c = load('keyed_t.cert.json')
c['statement']['input'] = open('free_t.json').read()
c['witness']['choice'] = {"t_i": ti, "frames":[]}
reseal(c); dump(c, 'forged_t_undecided.cert.json')
rc,o,e,t = verify('forged_t_undecided.cert.json'); print('forged', rc, o.splitlines()[-1] if o else '', e[:400])
