"""A minimal Foxglove WebSocket client for the tests: the JSON control messages, the binary
message frames, and protobuf decoding by field name from the advertised schemas (no
protobuf package: a wire-format reader and the FileDescriptorSet's field numbers)."""
from __future__ import annotations

import asyncio
import base64
import json
import struct

import websockets

SUBPROTOCOLS = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
MESSAGE_DATA = 0x01


def _varint(buf: bytes, i: int) -> tuple[int, int]:
    value, shift = 0, 0
    while True:
        b = buf[i]
        i += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if not b & 0x80:
            return value, i


def wire_fields(buf: bytes) -> dict[int, list]:
    """Protobuf wire format: field number -> its values (int, or bytes for length-delimited and fixed)."""
    out: dict[int, list] = {}
    i = 0
    while i < len(buf):
        key, i = _varint(buf, i)
        number, wire = key >> 3, key & 7
        if wire == 0:
            value, i = _varint(buf, i)
        elif wire == 2:
            n, i = _varint(buf, i)
            value, i = buf[i:i + n], i + n
        elif wire in (1, 5):
            size = 8 if wire == 1 else 4
            value, i = buf[i:i + size], i + size
        else:
            raise ValueError(f"wire type {wire}")
        out.setdefault(number, []).append(value)
    return out


def message_fields(schema_b64: str) -> dict[str, dict[str, tuple[int, str]]]:
    """From a base64 FileDescriptorSet: 'package.Message' -> field name -> (number, type name)."""
    out = {}
    for file in wire_fields(base64.b64decode(schema_b64)).get(1, []):
        f = wire_fields(file)
        package = f[2][0].decode() if 2 in f else ""
        for message in f.get(4, []):
            m = wire_fields(message)
            fields = {}
            for field in m.get(2, []):
                d = wire_fields(field)
                fields[d[1][0].decode()] = (d[3][0], d[6][0].decode().lstrip(".") if 6 in d else "")
            out[f"{package}.{m[1][0].decode()}"] = fields
    return out


class Decoder:
    """Protobuf messages of the advertised schemas as nested dicts of field name -> list of values."""

    def __init__(self) -> None:
        self.types: dict[str, dict[str, tuple[int, str]]] = {}

    def add(self, schema_b64: str) -> None:
        self.types.update(message_fields(schema_b64))

    def decode(self, type_name: str, data: bytes) -> dict[str, list]:
        fields = self.types[type_name]
        raw = wire_fields(data)
        out = {}
        for name, (number, sub) in fields.items():
            values = raw.get(number, [])
            out[name] = [self.decode(sub, v) if sub in self.types else v for v in values]
        return out


def double(value: bytes) -> float:
    return struct.unpack("<d", value)[0]


async def collect(url: str, topics: set[str], wanted: dict[str, int], on_subscribed, timeout_s: float) -> dict:
    """Connect, subscribe to ``topics``, call ``on_subscribed()``, and gather messages until every topic
    of ``wanted`` has that many (or the timeout). Returns server info, channels, messages by topic."""
    async with websockets.connect(url, subprotocols=SUBPROTOCOLS, proxy=None, max_size=None) as ws:
        info, channels, subs = None, {}, {}
        messages: dict[str, list[bytes]] = {t: [] for t in topics}
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        while loop.time() < deadline:
            if all(len(messages[t]) >= n for t, n in wanted.items()):
                break
            try:
                frame = await asyncio.wait_for(ws.recv(), max(0.01, deadline - loop.time()))
            except TimeoutError:
                break
            if isinstance(frame, str):
                msg = json.loads(frame)
                if msg["op"] == "serverInfo":
                    info = msg
                elif msg["op"] == "advertise":
                    channels.update({c["id"]: c for c in msg["channels"]})
                    requests = []
                    for c in msg["channels"]:
                        if c["topic"] in topics:
                            subs[len(subs) + 1] = c["topic"]
                            requests.append({"id": len(subs), "channelId": c["id"]})
                    await ws.send(json.dumps({"op": "subscribe", "subscriptions": requests}))
                    if requests and set(subs.values()) >= topics:
                        on_subscribed()
            elif frame[0] == MESSAGE_DATA:
                sub_id = struct.unpack_from("<I", frame, 1)[0]
                messages[subs[sub_id]].append(bytes(frame[13:]))
        return {"info": info, "channels": channels, "subprotocol": ws.subprotocol, "messages": messages,
                "subscribed": set(subs.values())}
