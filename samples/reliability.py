"""The reliability of held-out predictions, printed the same way by every sample's
eval_holdout.py: 10 equal-width confidence bins (the mean |confidence - accuracy| over the
non-empty bins and the cell-weighted ECE, then the bins themselves) and the mean gap over 10
equal-mass bins (tenths of the cells by confidence), which a bin of one or two cells does not
swing."""


def print_reliability(pairs):
    """pairs: (probability of the most probable class, whether that class is right) per cell."""
    bins = [[0, 0.0, 0] for _ in range(10)]  # cells, confidence sum, right
    for conf, right in pairs:
        b = bins[min(9, int(conf * 10))]
        b[0] += 1
        b[1] += conf
        b[2] += right
    gaps = [(abs(b[2] / b[0] - b[1] / b[0]), b[0]) for b in bins if b[0]]
    if not gaps:
        return
    ranked = sorted(pairs, key=lambda t: t[0])
    mass = [ranked[len(ranked) * i // 10:len(ranked) * (i + 1) // 10] for i in range(10)]
    mass_gaps = [abs(sum(r for _, r in m) / len(m) - sum(c for c, _ in m) / len(m)) for m in mass if m]
    print("  reliability of the most probable class: mean bin gap %.3f, ECE %.3f, equal-mass gap %.3f over %d cells" %
          (sum(g for g, _ in gaps) / len(gaps), sum(g * m for g, m in gaps) / len(pairs),
           sum(mass_gaps) / len(mass_gaps), len(pairs)))
    for i, b in enumerate(bins):
        if b[0]:
            print("    %.1f-%.1f %4d cells, mean confidence %.3f, accuracy %.3f" %
                  (i / 10, (i + 1) / 10, b[0], b[1] / b[0], b[2] / b[0]))
