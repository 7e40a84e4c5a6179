# usage: within.py EVALDIR... : per weight, the median over episodes of the within-episode std
import csv, sys, statistics as st
for d in sys.argv[1:]:
    ep = {}
    for r in csv.DictReader(open(d + '/explanations.csv')):
        ep.setdefault(r['episode'], []).append(r)
    names = ['crash', 'progress', 'forward', 'rotation', 'discomfort']
    out = []
    for n in names:
        stds = [st.pstdev([float(r[n]) for r in rows]) for rows in ep.values() if len(rows) > 1]
        out.append('%s %.3f' % (n[:5], st.median(stds)))
    print(d, ' '.join(out))
