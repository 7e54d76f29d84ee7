/* MAVLink framing over a buffer; see upr_mav_frame.h. */
#include "upr_mav_frame.h"

#include <stdbool.h>
#include <string.h>

/* CRC-16/MCRF4XX (polynomial 0x1021 reflected, 0x8408; init 0xFFFF), two
 * bytes per step: upr_crc16_table[i] is the CRC register i run through eight zero bits,
 * crc16_t1[i] through sixteen. A step XORs the next two bytes into the register
 * and looks both halves up. mavgen's crc_accumulate costs about 10
 * instructions a byte on a Cortex-M4, a call each; this about 4.
 * firmware/tests checks every entry against crc_accumulate. 1 KiB of flash. */
const uint16_t upr_crc16_table[256] = {
    0x0000u, 0x1189u, 0x2312u, 0x329Bu, 0x4624u, 0x57ADu, 0x6536u, 0x74BFu, 0x8C48u, 0x9DC1u, 0xAF5Au, 0xBED3u, 0xCA6Cu,
    0xDBE5u, 0xE97Eu, 0xF8F7u, 0x1081u, 0x0108u, 0x3393u, 0x221Au, 0x56A5u, 0x472Cu, 0x75B7u, 0x643Eu, 0x9CC9u, 0x8D40u,
    0xBFDBu, 0xAE52u, 0xDAEDu, 0xCB64u, 0xF9FFu, 0xE876u, 0x2102u, 0x308Bu, 0x0210u, 0x1399u, 0x6726u, 0x76AFu, 0x4434u,
    0x55BDu, 0xAD4Au, 0xBCC3u, 0x8E58u, 0x9FD1u, 0xEB6Eu, 0xFAE7u, 0xC87Cu, 0xD9F5u, 0x3183u, 0x200Au, 0x1291u, 0x0318u,
    0x77A7u, 0x662Eu, 0x54B5u, 0x453Cu, 0xBDCBu, 0xAC42u, 0x9ED9u, 0x8F50u, 0xFBEFu, 0xEA66u, 0xD8FDu, 0xC974u, 0x4204u,
    0x538Du, 0x6116u, 0x709Fu, 0x0420u, 0x15A9u, 0x2732u, 0x36BBu, 0xCE4Cu, 0xDFC5u, 0xED5Eu, 0xFCD7u, 0x8868u, 0x99E1u,
    0xAB7Au, 0xBAF3u, 0x5285u, 0x430Cu, 0x7197u, 0x601Eu, 0x14A1u, 0x0528u, 0x37B3u, 0x263Au, 0xDECDu, 0xCF44u, 0xFDDFu,
    0xEC56u, 0x98E9u, 0x8960u, 0xBBFBu, 0xAA72u, 0x6306u, 0x728Fu, 0x4014u, 0x519Du, 0x2522u, 0x34ABu, 0x0630u, 0x17B9u,
    0xEF4Eu, 0xFEC7u, 0xCC5Cu, 0xDDD5u, 0xA96Au, 0xB8E3u, 0x8A78u, 0x9BF1u, 0x7387u, 0x620Eu, 0x5095u, 0x411Cu, 0x35A3u,
    0x242Au, 0x16B1u, 0x0738u, 0xFFCFu, 0xEE46u, 0xDCDDu, 0xCD54u, 0xB9EBu, 0xA862u, 0x9AF9u, 0x8B70u, 0x8408u, 0x9581u,
    0xA71Au, 0xB693u, 0xC22Cu, 0xD3A5u, 0xE13Eu, 0xF0B7u, 0x0840u, 0x19C9u, 0x2B52u, 0x3ADBu, 0x4E64u, 0x5FEDu, 0x6D76u,
    0x7CFFu, 0x9489u, 0x8500u, 0xB79Bu, 0xA612u, 0xD2ADu, 0xC324u, 0xF1BFu, 0xE036u, 0x18C1u, 0x0948u, 0x3BD3u, 0x2A5Au,
    0x5EE5u, 0x4F6Cu, 0x7DF7u, 0x6C7Eu, 0xA50Au, 0xB483u, 0x8618u, 0x9791u, 0xE32Eu, 0xF2A7u, 0xC03Cu, 0xD1B5u, 0x2942u,
    0x38CBu, 0x0A50u, 0x1BD9u, 0x6F66u, 0x7EEFu, 0x4C74u, 0x5DFDu, 0xB58Bu, 0xA402u, 0x9699u, 0x8710u, 0xF3AFu, 0xE226u,
    0xD0BDu, 0xC134u, 0x39C3u, 0x284Au, 0x1AD1u, 0x0B58u, 0x7FE7u, 0x6E6Eu, 0x5CF5u, 0x4D7Cu, 0xC60Cu, 0xD785u, 0xE51Eu,
    0xF497u, 0x8028u, 0x91A1u, 0xA33Au, 0xB2B3u, 0x4A44u, 0x5BCDu, 0x6956u, 0x78DFu, 0x0C60u, 0x1DE9u, 0x2F72u, 0x3EFBu,
    0xD68Du, 0xC704u, 0xF59Fu, 0xE416u, 0x90A9u, 0x8120u, 0xB3BBu, 0xA232u, 0x5AC5u, 0x4B4Cu, 0x79D7u, 0x685Eu, 0x1CE1u,
    0x0D68u, 0x3FF3u, 0x2E7Au, 0xE70Eu, 0xF687u, 0xC41Cu, 0xD595u, 0xA12Au, 0xB0A3u, 0x8238u, 0x93B1u, 0x6B46u, 0x7ACFu,
    0x4854u, 0x59DDu, 0x2D62u, 0x3CEBu, 0x0E70u, 0x1FF9u, 0xF78Fu, 0xE606u, 0xD49Du, 0xC514u, 0xB1ABu, 0xA022u, 0x92B9u,
    0x8330u, 0x7BC7u, 0x6A4Eu, 0x58D5u, 0x495Cu, 0x3DE3u, 0x2C6Au, 0x1EF1u, 0x0F78u
};
static const uint16_t crc16_t1[256] = {
    0x0000u, 0x19D8u, 0x33B0u, 0x2A68u, 0x6760u, 0x7EB8u, 0x54D0u, 0x4D08u, 0xCEC0u, 0xD718u, 0xFD70u, 0xE4A8u, 0xA9A0u,
    0xB078u, 0x9A10u, 0x83C8u, 0x9591u, 0x8C49u, 0xA621u, 0xBFF9u, 0xF2F1u, 0xEB29u, 0xC141u, 0xD899u, 0x5B51u, 0x4289u,
    0x68E1u, 0x7139u, 0x3C31u, 0x25E9u, 0x0F81u, 0x1659u, 0x2333u, 0x3AEBu, 0x1083u, 0x095Bu, 0x4453u, 0x5D8Bu, 0x77E3u,
    0x6E3Bu, 0xEDF3u, 0xF42Bu, 0xDE43u, 0xC79Bu, 0x8A93u, 0x934Bu, 0xB923u, 0xA0FBu, 0xB6A2u, 0xAF7Au, 0x8512u, 0x9CCAu,
    0xD1C2u, 0xC81Au, 0xE272u, 0xFBAAu, 0x7862u, 0x61BAu, 0x4BD2u, 0x520Au, 0x1F02u, 0x06DAu, 0x2CB2u, 0x356Au, 0x4666u,
    0x5FBEu, 0x75D6u, 0x6C0Eu, 0x2106u, 0x38DEu, 0x12B6u, 0x0B6Eu, 0x88A6u, 0x917Eu, 0xBB16u, 0xA2CEu, 0xEFC6u, 0xF61Eu,
    0xDC76u, 0xC5AEu, 0xD3F7u, 0xCA2Fu, 0xE047u, 0xF99Fu, 0xB497u, 0xAD4Fu, 0x8727u, 0x9EFFu, 0x1D37u, 0x04EFu, 0x2E87u,
    0x375Fu, 0x7A57u, 0x638Fu, 0x49E7u, 0x503Fu, 0x6555u, 0x7C8Du, 0x56E5u, 0x4F3Du, 0x0235u, 0x1BEDu, 0x3185u, 0x285Du,
    0xAB95u, 0xB24Du, 0x9825u, 0x81FDu, 0xCCF5u, 0xD52Du, 0xFF45u, 0xE69Du, 0xF0C4u, 0xE91Cu, 0xC374u, 0xDAACu, 0x97A4u,
    0x8E7Cu, 0xA414u, 0xBDCCu, 0x3E04u, 0x27DCu, 0x0DB4u, 0x146Cu, 0x5964u, 0x40BCu, 0x6AD4u, 0x730Cu, 0x8CCCu, 0x9514u,
    0xBF7Cu, 0xA6A4u, 0xEBACu, 0xF274u, 0xD81Cu, 0xC1C4u, 0x420Cu, 0x5BD4u, 0x71BCu, 0x6864u, 0x256Cu, 0x3CB4u, 0x16DCu,
    0x0F04u, 0x195Du, 0x0085u, 0x2AEDu, 0x3335u, 0x7E3Du, 0x67E5u, 0x4D8Du, 0x5455u, 0xD79Du, 0xCE45u, 0xE42Du, 0xFDF5u,
    0xB0FDu, 0xA925u, 0x834Du, 0x9A95u, 0xAFFFu, 0xB627u, 0x9C4Fu, 0x8597u, 0xC89Fu, 0xD147u, 0xFB2Fu, 0xE2F7u, 0x613Fu,
    0x78E7u, 0x528Fu, 0x4B57u, 0x065Fu, 0x1F87u, 0x35EFu, 0x2C37u, 0x3A6Eu, 0x23B6u, 0x09DEu, 0x1006u, 0x5D0Eu, 0x44D6u,
    0x6EBEu, 0x7766u, 0xF4AEu, 0xED76u, 0xC71Eu, 0xDEC6u, 0x93CEu, 0x8A16u, 0xA07Eu, 0xB9A6u, 0xCAAAu, 0xD372u, 0xF91Au,
    0xE0C2u, 0xADCAu, 0xB412u, 0x9E7Au, 0x87A2u, 0x046Au, 0x1DB2u, 0x37DAu, 0x2E02u, 0x630Au, 0x7AD2u, 0x50BAu, 0x4962u,
    0x5F3Bu, 0x46E3u, 0x6C8Bu, 0x7553u, 0x385Bu, 0x2183u, 0x0BEBu, 0x1233u, 0x91FBu, 0x8823u, 0xA24Bu, 0xBB93u, 0xF69Bu,
    0xEF43u, 0xC52Bu, 0xDCF3u, 0xE999u, 0xF041u, 0xDA29u, 0xC3F1u, 0x8EF9u, 0x9721u, 0xBD49u, 0xA491u, 0x2759u, 0x3E81u,
    0x14E9u, 0x0D31u, 0x4039u, 0x59E1u, 0x7389u, 0x6A51u, 0x7C08u, 0x65D0u, 0x4FB8u, 0x5660u, 0x1B68u, 0x02B0u, 0x28D8u,
    0x3100u, 0xB2C8u, 0xAB10u, 0x8178u, 0x98A0u, 0xD5A8u, 0xCC70u, 0xE618u, 0xFFC0u
};

/* One step of two bytes: lo | hi << 8 XORed into the register. */
#define CRC16_PAIR(c, p0, p1)                                               \
    do {                                                                    \
        const uint32_t x_ = (c) ^ ((uint32_t)(p0) | ((uint32_t)(p1) << 8)); \
        (c) = crc16_t1[x_ & 0xFFu];                                         \
        (c) ^= upr_crc16_table[x_ >> 8];                                    \
    } while (0)

uint16_t upr_crc16_mcrf4xx(uint16_t crc, const uint8_t *data, size_t len)
{
    uint32_t c = crc;
    const uint8_t *p = data;
    const uint8_t *const octets_end = data + (len & ~(size_t)7u);
    while (p != octets_end) { /* eight bytes an iteration: the loop's own cost a quarter */
        CRC16_PAIR(c, p[0], p[1]);
        CRC16_PAIR(c, p[2], p[3]);
        CRC16_PAIR(c, p[4], p[5]);
        CRC16_PAIR(c, p[6], p[7]);
        p += 8;
    }
    if ((len & 4u) != 0u) {
        CRC16_PAIR(c, p[0], p[1]);
        CRC16_PAIR(c, p[2], p[3]);
        p += 4;
    }
    if ((len & 2u) != 0u) {
        CRC16_PAIR(c, p[0], p[1]);
        p += 2;
    }
    if ((len & 1u) != 0u) {
        c = (c >> 8) ^ upr_crc16_table[(c ^ *p) & 0xFFu];
    }
    return (uint16_t)c;
}

enum { V2_HEADER = MAVLINK_NUM_HEADER_BYTES, V1_HEADER = 6u, CHECKSUM = 2u };

/* A frame's whole length from its first bytes (n held): 0 while they do
 * not tell yet. *bad: MAVLink 2 incompatibility flags this node does not
 * know; mavgen drops the start byte, the length and the flags (3 bytes) and
 * hunts again from the next. */
static size_t frame_total(const uint8_t *p, size_t n, bool *bad)
{
    *bad = false;
    if (p[0] == MAVLINK_STX_MAVLINK1) {
        return n >= 2u ? (size_t)V1_HEADER + p[1] + CHECKSUM : 0u;
    }
    if (n < 3u) {
        return 0u;
    }
    if ((p[2] & ~MAVLINK_IFLAG_MASK) != 0u) {
        *bad = true;
        return 3u;
    }
    return (size_t)V2_HEADER + p[1] + CHECKSUM +
           ((p[2] & MAVLINK_IFLAG_SIGNED) != 0u ? MAVLINK_SIGNATURE_BLOCK_LEN : 0u);
}

/* newlib's memcpy and memset are byte loops (and GCC turns a plain byte
 * loop back into a call to them): here moves of eight, four, two and one
 * bytes, each a constant-size memcpy, which is a load and a store on a
 * Cortex-M4. n is at most 255. */
#if defined(__ARM_ARCH_6M__) && defined(__GNUC__) && !defined(__clang__)
/* ARMv6-M has no unaligned access, so a constant-size memcpy there is a call
 * of the byte loop: a byte loop of its own, which GCC must not turn back
 * into that call */
__attribute__((optimize("no-tree-loop-distribute-patterns"))) static void copy_bytes(uint8_t *dst, const uint8_t *src,
                                                                                     size_t n)
{
    size_t i = 0u;
    for (; i + 4u <= n; i += 4u) { /* four a pass: the loop's count and branch once for four bytes */
        dst[i] = src[i];
        dst[i + 1u] = src[i + 1u];
        dst[i + 2u] = src[i + 2u];
        dst[i + 3u] = src[i + 3u];
    }
    for (; i < n; i++) {
        dst[i] = src[i];
    }
}
#else
static void copy_bytes(uint8_t *dst, const uint8_t *src, size_t n)
{
    size_t i = 0u;
    for (; i + 8u <= n; i += 8u) {
        memcpy(&dst[i], &src[i], 8u);
    }
    if ((n & 4u) != 0u) {
        memcpy(&dst[i], &src[i], 4u);
        i += 4u;
    }
    if ((n & 2u) != 0u) {
        memcpy(&dst[i], &src[i], 2u);
        i += 2u;
    }
    if ((n & 1u) != 0u) {
        dst[i] = src[i];
    }
}
#endif

#if defined(__ARM_ARCH_6M__) && defined(__GNUC__) && !defined(__clang__)
/* as copy_bytes: on ARMv6-M a byte loop of its own, not newlib's memset */
__attribute__((optimize("no-tree-loop-distribute-patterns"))) static void zero_bytes(uint8_t *dst, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        dst[i] = 0u;
    }
}

/* the wire's ten header bytes, byte by byte (a memcpy is a call of newlib's byte loop here) */
static void copy_header(uint8_t *dst, const uint8_t *src)
{
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
    dst[3] = src[3];
    dst[4] = src[4];
    dst[5] = src[5];
    dst[6] = src[6];
    dst[7] = src[7];
    dst[8] = src[8];
    dst[9] = src[9];
}
#else
static void zero_bytes(uint8_t *dst, size_t n)
{
    static const uint8_t zeros[8] = { 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u };
    size_t i = 0u;
    for (; i + 8u <= n; i += 8u) {
        memcpy(&dst[i], zeros, 8u);
    }
    if ((n & 4u) != 0u) {
        memcpy(&dst[i], zeros, 4u);
        i += 4u;
    }
    if ((n & 2u) != 0u) {
        memcpy(&dst[i], zeros, 2u);
        i += 2u;
    }
    if ((n & 1u) != 0u) {
        dst[i] = 0u;
    }
}

static void copy_header(uint8_t *dst, const uint8_t *src)
{
    memcpy(dst, src, V2_HEADER); /* constant size: loads and stores */
}
#endif

/* One complete frame at p: msg and status as mavgen's parser leaves them
 * after the frame's last byte. */
static uint8_t frame_done(upr_mav_rx_t *rx, const uint8_t *p, mavlink_status_t *status, mavlink_message_t *msg,
                          const mavlink_msg_entry_t **entry)
{
    const bool v1 = p[0] == MAVLINK_STX_MAVLINK1;
    const size_t hl = v1 ? V1_HEADER : V2_HEADER;
    const uint8_t len = p[1];
    const uint8_t *const ck = &p[hl + len];
    const mavlink_msg_entry_t *e;
    uint16_t crc;
    uint8_t r;
    msg->magic = p[0];
    msg->len = len;
    if (v1) {
        status->flags |= MAVLINK_STATUS_FLAG_IN_MAVLINK1;
        msg->incompat_flags = 0u;
        msg->compat_flags = 0u;
        msg->seq = p[2];
        msg->sysid = p[3];
        msg->compid = p[4];
        msg->msgid = p[5];
    } else {
        status->flags &= (uint8_t)~MAVLINK_STATUS_FLAG_IN_MAVLINK1;
        /* mavlink_message_t holds the wire's ten header bytes from magic on
         * (mavgen's signature check hashes them there) */
        copy_header(&msg->magic, p);
    }
    copy_bytes((uint8_t *)_MAV_PAYLOAD_NON_CONST(msg), &p[hl], len);
    msg->ck[0] = ck[0];
    msg->ck[1] = ck[1];
    crc = upr_crc16_mcrf4xx(X25_INIT_CRC, &p[1], hl - 1u + len);
    e = rx->last;
    if (e == NULL || e->msgid != msg->msgid) {
        e = mavlink_get_msg_entry(msg->msgid);
        if (e != NULL) {
            rx->last = e;
        }
    }
    *entry = e;
    if (e == NULL) {
        r = MAVLINK_FRAMING_BAD_CRC; /* mavgen: no CRC_EXTRA, so no valid checksum */
    } else {
        const uint8_t fill = e->max_msg_len < MAVLINK_MAX_PAYLOAD_LEN ? e->max_msg_len : MAVLINK_MAX_PAYLOAD_LEN;
        crc = upr_crc16_mcrf4xx_byte(crc, e->crc_extra);
        if (len < fill) {
            zero_bytes((uint8_t *)&_MAV_PAYLOAD_NON_CONST(msg)[len],
                       (size_t)(fill - len)); /* short frames read as zeros */
        }
        r = (ck[0] == (uint8_t)(crc & 0xFFu) && ck[1] == (uint8_t)(crc >> 8)) ? MAVLINK_FRAMING_OK
                                                                              : MAVLINK_FRAMING_BAD_CRC;
    }
    if (!v1 && (msg->incompat_flags & MAVLINK_IFLAG_SIGNED) != 0u) {
        /* mavgen checks the signature of a frame whose CRC failed too, and
         * a valid one moves the replay timestamps on; so does this */
        bool ok;
        memcpy(msg->signature, &ck[CHECKSUM], MAVLINK_SIGNATURE_BLOCK_LEN);
        ok = mavlink_signature_check(status->signing, status->signing_streams, msg);
        if (r == MAVLINK_FRAMING_OK) {
            if (!ok && status->signing->accept_unsigned_callback != NULL &&
                status->signing->accept_unsigned_callback(status, msg->msgid)) {
                ok = true; /* mavgen: the application may take it anyway */
            }
            r = ok ? MAVLINK_FRAMING_OK : MAVLINK_FRAMING_BAD_SIGNATURE;
        }
    } else if (status->signing != NULL && r != MAVLINK_FRAMING_BAD_CRC &&
               (status->signing->accept_unsigned_callback == NULL ||
                !status->signing->accept_unsigned_callback(status, msg->msgid))) {
        r = MAVLINK_FRAMING_BAD_SIGNATURE; /* unsigned, on a link that signs */
    }
    if (r == MAVLINK_FRAMING_OK) {
        status->current_rx_seq = msg->seq;
        if (status->packet_rx_success_count == 0u) {
            status->packet_rx_drop_count = 0u;
        }
        status->packet_rx_success_count++;
    }
    /* mavgen keeps the computed checksum, or the wire's when it is wrong */
    msg->checksum = r == MAVLINK_FRAMING_BAD_CRC ? (uint16_t)(ck[0] | (ck[1] << 8)) : crc;
    status->msg_received = r;
    return r;
}

size_t upr_mav_rx_feed(upr_mav_rx_t *rx, mavlink_status_t *status, const uint8_t *data, size_t len,
                       mavlink_message_t *msg, uint8_t *result, const mavlink_msg_entry_t **entry)
{
    size_t k = 0u;
    *result = MAVLINK_FRAMING_INCOMPLETE;
    *entry = NULL;
    status->msg_received = MAVLINK_FRAMING_INCOMPLETE;
    while (k < len) {
        bool bad;
        size_t total, take;
        if (rx->n == 0u) {
            while (k < len && data[k] != MAVLINK_STX && data[k] != MAVLINK_STX_MAVLINK1) {
                k++; /* between frames, anything else is noise */
            }
            if (k == len) {
                break;
            }
            total = frame_total(&data[k], len - k, &bad);
            if (bad) {
                k += total;
                continue;
            }
            if (total != 0u && total <= len - k) {
                *result = frame_done(rx, &data[k], status, msg, entry); /* the whole frame in this read: in place */
                return k + total;
            }
            rx->buf[0] = data[k++];
            rx->n = 1u;
            continue;
        }
        total = frame_total(rx->buf, rx->n, &bad);
        if (total == 0u) {
            rx->buf[rx->n++] = data[k++]; /* the header's first bytes, one at a time */
            total = frame_total(rx->buf, rx->n, &bad);
            if (bad) {
                rx->n = 0u;
                continue;
            }
            if (total == 0u) {
                continue;
            }
        }
        take = total - rx->n < len - k ? total - rx->n : len - k;
        memcpy(&rx->buf[rx->n], &data[k], take);
        rx->n = (uint16_t)(rx->n + take);
        k += take;
        if (rx->n == total) {
            rx->n = 0u;
            *result = frame_done(rx, rx->buf, status, msg, entry);
            return k;
        }
    }
    return k;
}

uint16_t upr_mav_tx_frame(uint8_t *frame, mavlink_status_t *status, uint8_t sysid, uint8_t compid, uint32_t msgid,
                          uint8_t len, uint8_t crc_extra)
{
    uint8_t *const out = frame;
    uint8_t n = len;
    uint16_t crc;
    if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) != 0u ||
        (status->signing != NULL && (status->signing->flags & MAVLINK_SIGNING_FLAG_SIGN_OUTGOING) != 0u)) {
        return 0u;
    }
    while (n > 1u && out[V2_HEADER + n - 1u] == 0u) {
        n--; /* MAVLink 2 trims trailing zeros; the receiver fills them back */
    }
    /* the header in place: incompatibility flags 0 (unsigned), compatibility flags 0 */
    out[0] = MAVLINK_STX;
    out[1] = n;
    out[2] = 0u;
    out[3] = 0u;
    out[4] = status->current_tx_seq;
    out[5] = sysid;
    out[6] = compid;
    out[7] = (uint8_t)(msgid & 0xFFu);
    out[8] = (uint8_t)((msgid >> 8) & 0xFFu);
    out[9] = (uint8_t)((msgid >> 16) & 0xFFu);
    status->current_tx_seq = (uint8_t)(status->current_tx_seq + 1u);
    crc = upr_crc16_mcrf4xx(X25_INIT_CRC, &out[1], V2_HEADER - 1u + n);
    crc = upr_crc16_mcrf4xx_byte(crc, crc_extra);
    out[V2_HEADER + n] = (uint8_t)(crc & 0xFFu);
    out[V2_HEADER + n + 1u] = (uint8_t)(crc >> 8);
    return (uint16_t)(V2_HEADER + n + CHECKSUM);
}
