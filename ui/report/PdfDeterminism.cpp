#include "ui/report/PdfDeterminism.h"

#include <QRegularExpression>

namespace flutter::ui {

QByteArray withFixedPdfDates(QByteArray pdf, const QString& date) {
    static const QRegularExpression digits14("^[0-9]{14}$");
    const QByteArray fixed =
        digits14.match(date).hasMatch() ? date.toLatin1() : QByteArray("20000101000000");
    // Info dictionary dates: "/CreationDate (D:YYYYMMDDHHmmSS<tz>)", tz "Z" or "+HH'mm'".
    for (const QByteArray& key : {QByteArray("/CreationDate (D:"), QByteArray("/ModDate (D:")}) {
        int at = 0;
        while ((at = pdf.indexOf(key, at)) >= 0) {
            int i = at + key.size();
            int n = 0;
            for (; i < pdf.size() && pdf[i] != ')'; ++i)
                if (pdf[i] >= '0' && pdf[i] <= '9')
                    pdf[i] = n < fixed.size() ? fixed[n++] : '0';
                else if (pdf[i] == '-')
                    pdf[i] = '+';  // a negative zero offset reads oddly
            at = i;
        }
    }
    return pdf;
}

}  // namespace flutter::ui
