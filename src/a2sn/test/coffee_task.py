"""The scripted coffee task shared by the recogniser's unit tests and the node's rostests."""


def coffee_frames(table_z=0.8):
    """A coffee task as the perception sees it, 2 frames per second ({label: (x, y, z)} each):
    mug, coffee, milk, sugar brought in, then coffee, milk and sugar each lifted and put back;
    objects rest with their centre at ``table_z``."""
    home = {"mug": (0.1, 0.0, table_z), "nescafe": (0.3, 0.0, table_z), "milk": (0.5, 0.0, table_z),
            "sugar": (0.7, 0.0, table_z)}
    frames = []
    on_table = []
    for label in ("mug", "nescafe", "milk", "sugar"):
        on_table.append(label)
        frames += [{l: home[l] for l in on_table}] * 10
    for label in ("nescafe", "milk", "sugar"):
        x, y, z = home[label]
        for k in range(16):
            lifted = dict(frames[-1])
            lifted[label] = (x, y + 0.1, z + 0.1) if k < 10 else (x, y, z)
            frames.append(lifted)
    return frames
