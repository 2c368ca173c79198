#!/usr/bin/python3
"""A structure-side participant that checks checkpoint/restore of a fluid.

It couples with the implicit scheme (protocol version 2) as the structure, a
spherical cap (case keys structure.length_m, .half_angle_deg, .nodes)
descending at structure.velocity_m_per_s. The case must make the fluid iterate
exactly five times per step with constant relaxation 1 (so the loads it sends
at iteration k+1 are its raw answer to the STATE of iteration k). The peer
answers iterations 0, 1 and 3 with the same STATE and iteration 2 with a
different one (faster); a fluid that repeats its step bit for bit then sends
identical loads at iterations 1, 2 and 4. Exit 0 when it does, 1 when not.

Used by test_strong_coupling.py (Checkpoint.test_fluid_repeats_a_step_bit_for_bit)
with coupling.implicit {min_iterations: 5, max_iterations: 5, on_max_iterations:
"warn", acceleration: {type: "constant", relaxation: 1}}.
"""
import json
import math
import os
import struct
import sys

import zmq


def header(msg_type, **fields):
    return json.dumps(dict(type=msg_type, version=2, **fields)).encode()


def cap(length, angle, nodes, apex_y):
    k = angle / length
    x, y = [], []
    for i in range(nodes):
        s = length * i / (nodes - 1)
        x.append(math.sin(k * s) / k)
        y.append(apex_y - 2 * math.sin(0.5 * k * s) ** 2 / k)
    return x, y


def main():
    args = sys.argv[1:]
    case = json.load(open(args[args.index("--case") + 1]))
    if "--validate" in args:
        return 0
    c = case["structure"]
    n, velocity = c["nodes"], c["velocity_m_per_s"]
    endpoint = args[args.index("--endpoint") + 1]
    sock = zmq.Context.instance().socket(zmq.PAIR)
    sock.setsockopt(zmq.LINGER, 1000)
    sock.setsockopt(zmq.RCVTIMEO, 120000)
    sock.connect(endpoint)
    sock.send(header("HELLO", role="structure", name="repeat-structure-peer", token=os.environ["COSIM_RUN_TOKEN"],
                     count=n, scheme="implicit"))
    if json.loads(sock.recv())["type"] != "ACCEPT":
        return 1

    def state(step, t, dt, speed, iteration=None):
        x, y = cap(c["length_m"], math.radians(c["half_angle_deg"]), n, velocity * t)
        h = dict(step=step, t=t, dt=dt, count=n, arrays=["x", "y", "u", "v"],
                 scalars={"payload_position": velocity * t - 5.0, "payload_velocity": speed, "payload_force": 0.0})
        if iteration is not None:
            h["iteration"] = iteration
        pack = lambda values: struct.pack("<%dd" % n, *values)
        return [header("STATE", **h), pack(x), pack(y), pack([0.0] * n), pack([speed] * n)]

    sock.send_multipart(state(0, 0.0, 0.0, velocity))
    steps = 0
    while True:
        frames = sock.recv_multipart()
        h = json.loads(frames[0])
        if h["type"] == "BYE":
            sock.send(header("BYE", step=h["step"], t=h["t"], dt=0.0, count=0))
            print("repeat-structure-peer: %d steps, repeats identical" % steps, flush=True)
            return 0
        if h["type"] != "LOADS":
            print("repeat-structure-peer: got", h, flush=True)
            return 1
        k, t, dt = h["iteration"], h["t"], h["dt"]
        if k == 0:
            loads = {}
        loads[k] = frames[1]
        if k == 4:
            if not (loads[1] == loads[2] == loads[4]):
                a, b, d = (struct.unpack("<%dd" % n, loads[i]) for i in (1, 2, 4))
                print("repeat-structure-peer: step %d: loads of iterations 1, 2, 4 differ by %g, %g Pa" % (h["step"], max(abs(p - q) for p, q in zip(a, b)), max(abs(p - q) for p, q in zip(a, d))), flush=True)
                return 1
            steps += 1
        speed = 1.5 * velocity if k == 2 else velocity
        sock.send_multipart(state(h["step"] + 1, t + dt, dt, speed, k))


if __name__ == "__main__":
    sys.exit(main())
