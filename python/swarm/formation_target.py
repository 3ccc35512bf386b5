"""The formation's target and error, p*_i = A r_i + b (as swarm-report
computes them): shared by swarm-export and swarm-view."""
import math

import swarmmsg


def dims(info):
    """3 in a 3D formation, else 2 (a 2D formation's error is horizontal)."""
    return 3 if info.dimension == 3 else 2


def target(info, affine, r):
    """p* = A r + b [m] for nominal r, as a 3-vector (2D: z = b[2], the rest of A is identity)."""
    return [sum(affine.A[row][c] * r[c] for c in range(3)) + affine.b[row] for row in range(3)]


def formation_error(info, affine, p_W):
    """(stacked error [m], {follower id (str): error [m]}), or None when a
    follower has no position in `p_W` ({agent id: p_W})."""
    n, per = dims(info), {}
    for i, role, r in zip(info.agent_id, info.role, info.nominal):
        if role != swarmmsg.agent_pose_t.ROLE_FOLLOWER:
            continue
        if i not in p_W:
            return None
        t = target(info, affine, r)
        per[str(i)] = math.sqrt(sum((p_W[i][d] - t[d]) ** 2 for d in range(n)))
    return math.sqrt(sum(e * e for e in per.values())), per
