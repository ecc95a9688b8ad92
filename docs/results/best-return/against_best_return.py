#!/usr/bin/python3
"""Tuned Q-learning's return against the best return (the oracle's `return` preset) per Table IV row.

Usage: against_best_return.py RESULTS.JSONL   (an experiment with qlearning=tuned, oracle=return and
oracle=best on the same fields). Prints a Markdown table: per row the mean returns, the ratio of
their sums, the worst field, how many best returns were proven, the oracle best's mean return and
Q-learning's EC over each optimum's.
"""
import json,collections,sys
rows=collections.defaultdict(dict)
for l in open(sys.argv[1]):
    j=json.loads(l)
    key=(j['preset'],j['configuration']['pois'],j['configuration']['fires'],j['configuration']['obstacles'])
    rows[key].setdefault(j['seed'],{})[j['planner']+':'+j['planner_preset']]=j
order=sorted(rows, key=lambda k:(int(k[0][6:]),-k[1]))
print("| row | fields | qlearning tuned return | oracle return return | ratio (sum/sum) | worst field (ratio, seed) | return proven | oracle best return | tuned / best EC | tuned / return EC |")
print("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|")
for key in order:
    seeds=rows[key]
    rs=[]; q=b=o=0; qe=be=oe=0; ex=0; n=0
    for s,d in sorted(seeds.items()):
        if 'qlearning:tuned' in d and 'oracle:return' in d and 'oracle:best' in d:
            Q=d['qlearning:tuned']; R=d['oracle:return']; B=d['oracle:best']
            n+=1; q+=Q['reward']; o+=R['reward']; b+=B['reward']; qe+=Q['energy']; oe+=R['energy']; be+=B['energy']; ex+=bool(R.get('exact'))
            rs.append((Q['reward']/R['reward'], s))
    if not n: continue
    w=min(rs)
    print(f"| {key[0]} ({key[1]}, {key[2]}, {key[3]}) | {n} | {q/n:.4f} | {o/n:.4f} | {q/o:.5f} | {w[0]:.5f} (seed {w[1]}) | {ex} of {n} | {b/n:.4f} | {qe/be:.4f} | {qe/oe:.4f} |")
