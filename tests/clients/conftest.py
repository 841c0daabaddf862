from tests.zenoh_util import make_client

__all__ = ["make_client"]
