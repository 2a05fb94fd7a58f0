/* peers_none.c - keeps the peer library non-empty when no peer is installed */
#include "peers.h"
int rtri_acc_peers_none(void);
int rtri_acc_peers_none(void) { return 0; }
