"""The README's safe Dask recipe, in miniature: a scheduler on loopback that speaks only TLS
(a throwaway CA and certificates made here with the openssl command) takes the campaign's
client, configured through Dask's own settings, and refuses a client without a certificate
of its CA: one with a certificate of its own making, or one without TLS."""
import shutil
import subprocess

import dask
import pytest
from distributed import LocalCluster
from distributed.security import Security

from corridor_bringup import campaign_engine

pytestmark = pytest.mark.skipif(shutil.which("openssl") is None, reason="needs the openssl command")


def make_certificates(folder) -> dict[str, str]:
    """A CA, one certificate it signed (for 127.0.0.1) and a self-signed one: paths of ca.pem,
    node.pem, node.key, self.pem, self.key."""
    def openssl(*args: str) -> None:
        subprocess.run(["openssl", *args], cwd=folder, check=True, capture_output=True)

    for name, subject in (("ca", "/CN=campaign test CA"), ("self", "/CN=127.0.0.1")):
        openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", f"{name}.key", "-out", f"{name}.pem",
                "-days", "1", "-subj", subject)
    openssl("req", "-newkey", "rsa:2048", "-nodes", "-keyout", "node.key", "-out", "node.csr", "-subj", "/CN=127.0.0.1")
    (folder / "san.ext").write_text("subjectAltName=IP:127.0.0.1\n")
    openssl("x509", "-req", "-in", "node.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial", "-out",
            "node.pem", "-days", "1", "-extfile", "san.ext")
    return {name: str(folder / name) for name in ("ca.pem", "node.pem", "node.key", "self.pem", "self.key")}


def test_a_tls_scheduler_on_loopback_takes_the_campaign_and_refuses_a_client_without_a_certificate(tmp_path):
    pem = make_certificates(tmp_path)
    security = Security(tls_ca_file=pem["ca.pem"], tls_scheduler_cert=pem["node.pem"],
                        tls_scheduler_key=pem["node.key"], tls_worker_cert=pem["node.pem"],
                        tls_worker_key=pem["node.key"], tls_client_cert=pem["node.pem"],
                        tls_client_key=pem["node.key"], require_encryption=True)
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tls", host="127.0.0.1",
                         security=security, dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tls://127.0.0.1:")
        client_tls = {"distributed.comm.tls.ca-file": pem["ca.pem"],
                      "distributed.comm.tls.client.cert": pem["node.pem"],
                      "distributed.comm.tls.client.key": pem["node.key"], "distributed.comm.require-encryption": True}
        with dask.config.set(client_tls), campaign_engine.engine(address, None) as (client, window):
            assert window == 1 and client.submit(sum, [1, 2, 3]).result() == 6
        without = {**client_tls, "distributed.comm.tls.client.cert": pem["self.pem"],
                   "distributed.comm.tls.client.key": pem["self.key"], "distributed.comm.timeouts.connect": "3s"}
        with dask.config.set(without), pytest.raises((OSError, TimeoutError)):
            with campaign_engine.engine(address, None):
                pass
        plain = address.replace("tls://", "tcp://")
        with dask.config.set({"distributed.comm.timeouts.connect": "3s"}), pytest.raises((OSError, TimeoutError)):
            with campaign_engine.engine(plain, None):
                pass
