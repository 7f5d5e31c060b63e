"""placeholder replaced below"""


def extrusion_round_or_cut_join(*args):
    raise NotImplementedError("TUBE_JN_CUT / TUBE_JN_ROUND")
