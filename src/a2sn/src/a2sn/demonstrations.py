"""Demonstrations recorded from the running system -> labelled sequences (``a2sn demonstrations``).

Each bag holds one demonstration of an action: the kitchen_msgs/ObjectArray frames the system
published (/kitchen/objects). Its frames go through the node's own input check and event
extraction (message_check.InputCheck.check_message, events.extractor_from_params, with the
node's parameters), and every stretch of frames in which an event is active becomes one event
interval, in seconds from the bag's first frame. An interval still open at the last frame ends
there. Objects are the names the labels map to (a label no mapping names is its own object), so
new objects reach the CSV as the recogniser names them; "" and "unknown" are no object.

Offline only: rosbag (python3-rosbag) is imported when a bag is read, never by the node.
"""
import os

from .errors import A2SNError
from .events import extractor_from_params
from .message_check import input_check_from_params
from .objects import KitchenObjects
from .sequences import Sequence, load_labelled_sequences, read_labelled_csv, write_labelled_csv
from .yaml_files import load_yaml

OBJECTS_TYPE = "kitchen_msgs/ObjectArray"
NO_OBJECT_LABELS = ("", "unknown")  # the recogniser's undecided and reject labels


def node_params(params_file=None, config_dir=None):
    """The node's parameters: a YAML mapping (``rosparam get /action_recognition``), else the
    package's config/events.yaml with config/labels.yaml as ``labels``."""
    if params_file:
        params = load_yaml(params_file)
        if not isinstance(params, dict):
            raise A2SNError("%s: expected a mapping of the node's parameters" % params_file)
        return params
    config_dir = config_dir or os.path.dirname(package_config("events.yaml"))
    params = load_yaml(os.path.join(config_dir, "events.yaml"))
    params["labels"] = load_yaml(os.path.join(config_dir, "labels.yaml"))
    return params


def package_config(name):
    """The path of a file of a2sn's config/ (found by rospkg, as installed or in the workspace)."""
    import rospkg
    try:
        return os.path.join(rospkg.RosPack().get_path("a2sn"), "config", name)
    except rospkg.ResourceNotFound:
        raise A2SNError("package a2sn not found (source devel/setup.bash?): give the file") from None


def read_object_frames(path, topic):
    """The ObjectArray messages of ``topic`` in a bag, in the order recorded."""
    import rosbag
    try:
        bag = rosbag.Bag(path)
    except (rosbag.ROSBagException, OSError) as e:
        raise A2SNError("%s: cannot read the bag: %s" % (path, e)) from None
    with bag:
        topics = bag.get_type_and_topic_info().topics
        if topic not in topics:
            raise A2SNError("%s: no messages on %s (topics: %s)" % (path, topic, ", ".join(sorted(topics)) or "none"))
        if topics[topic].msg_type != OBJECTS_TYPE:
            raise A2SNError("%s: %s holds %s, not %s" % (path, topic, topics[topic].msg_type, OBJECTS_TYPE))
        return [msg for _, msg, _ in bag.read_messages(topics=[topic])]


def demonstration_objects(frames, params):
    """The object names the frames' labels map to and those of the labels mapping, sorted."""
    labels = params.get("labels") or {}
    if not isinstance(labels, dict):
        raise A2SNError("labels must be a mapping from perception label to object name")
    seen = {obj.label for frame in frames for obj in frame.objects}
    return sorted(({labels.get(label, label) for label in seen} | set(labels.values())) - set(NO_OBJECT_LABELS))


def frame_intervals(frames, extractor, input_check, where="frames"):
    """[(event id, start_s, end_s)] of the events active over ``frames``, from the first frame."""
    first = last = None
    open_since, intervals = {}, []
    for index, msg in enumerate(frames):
        verdict = input_check.check_message(msg)
        if verdict.restart:
            raise A2SNError("%s: frame %d goes back in time: one demonstration per bag" % (where, index))
        if verdict.observations is None:
            continue
        stamp = msg.header.stamp.to_sec()
        first = stamp if first is None else first
        last = stamp
        active = set(extractor.update(stamp, verdict.observations))
        for event in active - set(open_since):
            open_since[event] = stamp
        for event in set(open_since) - active:
            intervals.append((event, open_since.pop(event) - first, stamp - first))
    if first is None:
        raise A2SNError("%s: no frame passed the input check (frame id, stamps)" % where)
    intervals += [(event, since - first, last - first) for event, since in open_since.items()]
    return sorted(intervals, key=lambda iv: (iv[1], iv[0]))


def demonstration(path, action, topic, params):
    """One bag -> (Sequence named after the bag, its KitchenObjects)."""
    frames = read_object_frames(path, topic)
    objects = KitchenObjects(demonstration_objects(frames, params))
    extractor = extractor_from_params(objects, params)
    intervals = frame_intervals(frames, extractor, input_check_from_params(params), path)
    if not intervals:
        raise A2SNError("%s: no object became an event in %d frames of %s" % (path, len(frames), topic))
    name = os.path.splitext(os.path.basename(path))[0]
    return Sequence(name, action, intervals), objects


def record_demonstrations(bags, action, topic, out, append=False, params=None):
    """Writes ``out`` (labelled-sequences CSV): the demonstrations of ``bags``, after the
    sequences already in ``out`` with ``append``. Nothing is written when anything fails."""
    if not action or not action.strip():
        raise A2SNError("--action must be a non-empty name")
    params = node_params() if params is None else params
    names, sequences = [], []
    if append and os.path.exists(out):
        names = sorted({row[0] for _, _, _, rows in read_labelled_csv(out) for row in rows})
    demonstrations = [demonstration(path, action, topic, params) for path in bags]
    for _, objects in demonstrations:
        names += [n for n in objects.names if n not in names]
    everything = KitchenObjects(names)
    if append and os.path.exists(out):
        sequences = load_labelled_sequences(out, objects=everything)[1][0]
    taken = {seq.name for seq in sequences}
    for seq, objects in demonstrations:
        if seq.name in taken:
            raise A2SNError("sequence %s is already in %s: name the bags apart" % (seq.name, out))
        taken.add(seq.name)
        sequences.append(Sequence(seq.name, action, [(everything.event_id(objects.object_name(e), e % 10), s, t)
                                                     for e, s, t in seq.intervals]))
    extra = sorted({c for seq in sequences for c in seq.attributes})
    partial = out + ".part"
    write_labelled_csv(partial, sequences, everything, extra)
    os.replace(partial, out)
    return [seq for seq, _ in demonstrations]


def add_command(sub):
    """The ``a2sn demonstrations`` subcommand (cli.COMMANDS)."""
    p = sub.add_parser("demonstrations", help="bags of /kitchen/objects recorded from the running system, one "
                                              "demonstration each -> labelled-sequences CSV (the node's events)")
    p.add_argument("--bag", nargs="+", required=True, metavar="FILE", help="one demonstration per bag")
    p.add_argument("--action", required=True, help="the action demonstrated")
    p.add_argument("--topic", default="/kitchen/objects", help="kitchen_msgs/ObjectArray topic (default %(default)s)")
    p.add_argument("--params", metavar="YAML", help="the node's parameters (rosparam get /action_recognition); "
                                                    "default: a2sn's config/events.yaml and labels.yaml")
    p.add_argument("--out", required=True, metavar="CSV")
    p.add_argument("--append", action="store_true", help="keep the sequences already in --out")
    p.set_defaults(func=_cmd_demonstrations)


def _cmd_demonstrations(args):
    params = node_params(args.params)
    for seq in record_demonstrations(args.bag, args.action, args.topic, args.out, args.append, params):
        print("%-24s %s: %d events over %.1f s" % (seq.name, seq.action, len(seq.intervals), seq.duration))
    print("-> %s" % args.out)
    return 0
