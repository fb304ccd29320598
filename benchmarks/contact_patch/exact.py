#!/usr/bin/env python3
"""The contact patch test in one dimension: two blocks of height H in a
channel (lateral sides sliding, bottom and top clamped), the upper one grown
isotropically by the stretch s, pressing on the lower one through the
penalty of the contact term. Plane strain, neo-Hookean with shear modulus mu
and bulk modulus K (doc/theory.md). Prints the contact pressure p (the
compressive first Piola-Kirchhoff stress -P_yy), the stretches of the two
blocks and the penetration into the skin, pen = delta - gap, from
p = 2 k f(pen) with k = kappa K / a (both faces are slaves, so the
interface carries twice the force of one) and the force law of the
penalty with onset width w (doc/theory.md, "Contact"):
f(r) = r for r >= w/2, (r + w/2)^2 / (2 w) for |r| < w/2, 0 below.

  exact.py s H mu K kappa a gap0 skin [w]

with gap0 the initial gap, skin the skin thickness and w the onset width
(absolute; default 0, the plain quadratic penalty)."""
import math
import sys


def p_yy(lam, s, mu, K):
    """P_yy for F = diag(1, lam) in plane strain with growth G = s I."""
    a = [1.0 / s, lam / s, 1.0]  # diagonal of A = F G^-1, embedded in 3D
    J = a[0] * a[1] * a[2]
    I1 = sum(x * x for x in a)
    dW = mu * J ** (-2.0 / 3.0) * (a[1] - I1 / 3.0 / a[1]) + K * J * (J - 1) / a[1]
    return s * s * dW / s  # det G * dW/dA_yy * G^-1_yy


def force(r, w):
    """The penalty force per unit k of the overlap r."""
    if w > 0.0 and r < 0.5 * w:
        return 0.0 if r <= -0.5 * w else (r + 0.5 * w) ** 2 / (2.0 * w)
    return r


def solve(s, H, mu, K, kappa, a, gap0, skin, w=0.0):
    k = kappa * K / a
    # Unknowns: lam1 (lower), lam2 (upper), pen. Equations:
    #   P(lam1, 1) = -2 k f(pen),  P(lam2, s) = -2 k f(pen),
    #   gap0 + 2H - (lam1 + lam2) H = skin - pen.
    x = [1.0, s, 0.0]

    def residual(x):
        lam1, lam2, pen = x
        return [p_yy(lam1, 1.0, mu, K) + 2 * k * force(pen, w),
                p_yy(lam2, s, mu, K) + 2 * k * force(pen, w),
                gap0 + 2 * H - (lam1 + lam2) * H - skin + pen]

    for _ in range(100):
        r = residual(x)
        if max(abs(v) for v in r) < 1e-14:
            break
        J = []
        for j in range(3):
            h = 1e-7 * max(1.0, abs(x[j]))
            y = list(x)
            y[j] += h
            ry = residual(y)
            J.append([(ry[i] - r[i]) / h for i in range(3)])
        # Solve J^T dx = -r (J was built column-wise).
        A = [[J[j][i] for j in range(3)] for i in range(3)]
        b = [-v for v in r]
        for c in range(3):
            piv = max(range(c, 3), key=lambda i: abs(A[i][c]))
            A[c], A[piv] = A[piv], A[c]
            b[c], b[piv] = b[piv], b[c]
            for i in range(c + 1, 3):
                f = A[i][c] / A[c][c]
                for j in range(c, 3):
                    A[i][j] -= f * A[c][j]
                b[i] -= f * b[c]
        dx = [0.0] * 3
        for i in reversed(range(3)):
            dx[i] = (b[i] - sum(A[i][j] * dx[j] for j in range(i + 1, 3))) / A[i][i]
        x = [x[i] + dx[i] for i in range(3)]
    lam1, lam2, pen = x
    return {"p": -p_yy(lam1, 1.0, mu, K), "lambda_lower": lam1,
            "lambda_upper": lam2, "penetration": pen}


if __name__ == "__main__":
    args = [float(v) for v in sys.argv[1:10]]
    for key, value in solve(*args).items():
        print(f"{key} {value:.10g}")
